// Frame-capture regression tests: scripts under tests/scripts capture frames; each capture is compared with
// the golden of the same name in tests/golden within the written tolerance (engine/image/compare.h:
// at most 5/255 per channel on at least 99.9% of the pixels). A failure leaves NAME.png (actual) and
// NAME.diff.png beside the test output; a missing golden is reported as missing. tools/update_goldens.sh
// regenerates them.
#include <fstream>
#include <regex>

#include "engine/image/compare.h"
#include "harness.h"
#include "tools/compare/compare_report.h"

namespace kf::test {
namespace {

class GoldenTest : public VulkanTest {
 protected:
  // Runs tests/scripts/NAME.kfs and checks every capture it made.
  void check_script(const std::string& name) {
    const fs::path script = source_dir() / "tests" / "scripts" / (name + ".kfs");
    std::ifstream in(script);
    ASSERT_TRUE(in) << "missing script " << script;
    std::stringstream text;
    text << in.rdbuf();
    // The animation file is the wave sample, or the one a first line "# animation: PATH" names (from the
    // source root); tools/update_goldens.sh reads the same line.
    std::string animation = (source_dir() / "assets/animations/wave.json").string();
    const std::string header = "# animation: ";
    if (text.str().rfind(header, 0) == 0) {
      const std::string first = text.str().substr(header.size(), text.str().find('\n') - header.size());
      animation = (source_dir() / first).string();
    }
    // A second line "# scene: PATH" (from the source root) opens a scene of your own instead of the robots.
    std::string scene;
    const std::string scene_header = "# scene: ";
    if (const auto at = text.str().find("\n" + scene_header); at != std::string::npos) {
      const auto from = at + 1 + scene_header.size();
      scene = (source_dir() / text.str().substr(from, text.str().find('\n', from) - from)).string();
    }
    ScriptRunner runner(make_editor(animation, 512, 512, scene), *renderer_);
    ASSERT_NO_THROW(runner.run_text(text.str(), script.string())) << log_.str();

    const std::regex capture_line(R"(^\s*capture\s+(\S+)\.png)");
    int captures = 0;
    std::istringstream lines(text.str());
    for (std::string line; std::getline(lines, line);) {
      std::smatch m;
      if (!std::regex_search(line, m, capture_line)) continue;
      ++captures;
      const std::string capture = m[1];
      const fs::path golden = source_dir() / "tests" / "golden" / (capture + ".png");
      const fs::path actual = out_dir_ / (capture + ".png");
      if (!fs::exists(golden)) {
        ADD_FAILURE() << "golden missing: " << golden << " (actual frame at " << actual
                      << "; tools/update_goldens.sh makes it)";
        continue;
      }
      // A failure writes the keyframer-compare report (expected, actual, difference, flip) and names it.
      if (const auto failure =
              check_golden(golden.string(), actual.string(), (out_dir_ / (capture + ".report")).string())) {
        ADD_FAILURE() << *failure;
      }
    }
    EXPECT_GT(captures, 0) << "the script captures nothing";
  }
};

// The default view: the sky camera at (0, 0.25, 4) looking down -z, red robot1 left and blue robot2 right with
// arms reaching toward each other, green ground below the horizon, the green wireframe arcball centred on the
// world origin, about 266 pixels across, its edges lit like the shapes (darker toward the rim and the lower left,
// where they face away from the lights). Diffuse shading from the two lights.
TEST_F(GoldenTest, DefaultView) { check_script("default_view"); }

// 'f': the same picture with plain colours (solid shading), the arcball still drawn, one flat green.
TEST_F(GoldenTest, SolidShading) { check_script("solid_view"); }

// 'v' once: robot1's eye, inside its torso looking down -z: the sky over the ground's far edge (the horizon
// at about row 389). 'v' twice: robot2's eye, the same. 'v' three times: the sky camera again.
TEST_F(GoldenTest, EachEye) { check_script("each_eye"); }

// 'p' then a click on robot1's upper right arm: the arcball moves onto that arm's shoulder joint, small
// (its screen radius is a quarter of the window). Clicking the ground afterwards picks nothing and the
// arcball is back at the world origin.
TEST_F(GoldenTest, Pick) { check_script("pick"); }

// Onion skins (tests/scripts/onion.kfs): stopped at keyframe 4 of the wave, a see-through orange ghost of the
// keyframe before and a cyan one of the keyframe after around robot1's waving forearm (the parts that do not move
// hide their ghosts: ghosts are depth-tested and write no depth); then playing at t = 1.5, the ghosts of the
// segment's two keyframes on either side of the forearm.
TEST_F(GoldenTest, OnionSkins) { check_script("onion"); }

// Motion trails: robot1's picked forearm in the wave (a short yellow arc from the elbow, orange keyframe dots), and
// both torsos in the walk (robot1's trail a line of dots through its torso; robot2's hidden inside it).
TEST_F(GoldenTest, TrailOfAPickedPart) { check_script("trail_hand"); }
TEST_F(GoldenTest, TrailsOfBothTorsos) { check_script("trail_torsos"); }

// The bundled wave sample (robot1 raises and waves its right arm) at steps 0, 60, 120 and 300 of playback.
TEST_F(GoldenTest, PlaybackOfSample) { check_script("playback"); }

// 'a' hides the arcball: the default view without the wireframe sphere.
TEST_F(GoldenTest, ArcballHidden) { check_script("arcball_hidden"); }

// A 640 x 360 window: the same 60-degree vertical field, wider; and 300 x 600, where the field widens so the
// narrow side still sees 60 degrees.
TEST_F(GoldenTest, Resize) { check_script("resize"); }

// robot1 on a square path (0.9 units a side, in the view plane), halfway along the top edge (t = 1.5): lifted
// 0.9 and moved 0.45 right, its torso's top out of the picture and its legs mid-view. With linear interpolation
// it is on the edge; with Catmull-Rom it bulges out of the square, some 12 pixels higher; robot2 is unmoved.
TEST_F(GoldenTest, CatmullRomCurveNextToLinear) { check_script("curve"); }

// The mannequin (assets/characters/mannequin.glb), a scene of your own: from the sky camera, which frames the whole
// figure (its bounding sphere fills the view's height), it stands in its T pose on the green ground, arms out,
// facing us, its skin the warm and cool checks of its texture under the two lights; the arcball on the world origin
// at its feet. Then its left forearm (our right) picked and turned about the elbow until the hand is above the
// head, the tube bending smoothly at the elbow (skinned in the vertex shader), the arcball on the elbow, about half
// the window across. Then, through 'v', the front camera's eye, from the figure's front left and a little above it:
// the raised forearm behind the arcball's wires, the ground's far edge tilted. Last, 'a' and 'b': the arcball
// hidden and the bones shown over the mesh in its green, lines from joint to child joint (spine, neck and head up
// the middle; shoulders, elbows and wrists; hips, knees and ankles) with a small dot at each joint.
TEST_F(GoldenTest, Mannequin) { check_script("mannequin"); }

}  // namespace
}  // namespace kf::test
