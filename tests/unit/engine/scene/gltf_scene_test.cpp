// A scene of your own read from glTF (docs/manual.md, "A scene of your own"): the frame's order and names, T R S,
// the sky camera and ground, meshes, skins, cameras, and one line for each file Keyframer refuses. Skinning is
// checked against glTF's formula evaluated here from the file's own numbers, not through the reader's.
#include <gtest/gtest.h>

#include <png.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <iterator>

#include "engine/anim/animation_file.h"
#include "engine/anim/scene_frame.h"
#include "engine/scene/gltf_scene.h"
#include "engine/scene/robot_scene.h"
#include "test_characters.h"

namespace kf::test {
namespace {

Scene read(GltfBuilder& b, bool binary = false) { return parse_gltf_scene(binary ? b.glb() : b.gltf(), "test.gltf"); }

std::string refusal(GltfBuilder& b) {
  try {
    read(b);
  } catch (const SceneFileError& e) {
    return e.what();
  }
  return "(read without a word)";
}

TEST(GltfScene, TheFrameIsSkyGroundThenTheNodesInPreorderWithTheirNames) {
  GltfBuilder b("keyframer tests", false);
  b.add("nodes", {{"name", "root"}, {"children", {2, 1}}});  // 0
  b.add("nodes", {{"name", "twin"}});                        // 1
  b.add("nodes", {{"children", {3}}});                       // 2: unnamed
  b.add("nodes", {{"name", "twin"}});                        // 3: a repeat
  b.add("nodes", {{"name", "sky"}});                         // 4: a second root, named as the sky camera is
  b.add("nodes", {{"name", "unused"}});                      // 5: in no scene
  b.doc()["scenes"] = {{{"nodes", {5}}}, {{"nodes", {0, 4}}}};
  b.doc()["scene"] = 1;
  const Scene s = read(b);
  EXPECT_EQ(s.node_names(), (std::vector<std::string>{"sky", "ground", "root", "node2", "twin", "twin.1", "sky.4"}));
  EXPECT_EQ(s.parents, (std::vector<int>{-1, -1, -1, 2, 3, 2, -1}));
  EXPECT_FALSE(s.robots());
  EXPECT_EQ(s.eyes.size(), 1u);
  // Without "scene", scene 0.
  b.doc().erase("scene");
  EXPECT_EQ(read(b).node_names(), (std::vector<std::string>{"sky", "ground", "unused"}));
}

TEST(GltfScene, TandRAreTheRbtAndSIsTheFileScaleAndAMatrixIsDecomposed) {
  GltfBuilder b("keyframer tests", false);
  const glm::dquat q = glm::angleAxis(0.7, glm::normalize(glm::dvec3(1, 2, 3)));
  b.add("nodes",
        {{"name", "trs"}, {"translation", {1, 2, 3}}, {"rotation", {q.x, q.y, q.z, q.w}}, {"scale", {2, 2, 2}}});
  const glm::dmat4 m =
      glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(4, 5, 6)) * glm::mat4_cast(q), glm::dvec3(1, 3, 0.5));
  std::vector<double> cols;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) cols.push_back(m[c][r]);
  b.add("nodes", {{"name", "matrix"}, {"matrix", cols}});
  b.doc()["scenes"] = {{{"nodes", {0, 1}}}};
  const Scene s = read(b);
  const SgRbtNode& trs = *s.rbt_nodes[2];
  EXPECT_EQ(trs.rbt().t, Vec3(1, 2, 3));
  EXPECT_NEAR(std::abs(glm::dot(trs.rbt().r, q)), 1.0, 1e-12);
  EXPECT_EQ(trs.scale(), Vec3(2.0));
  const SgRbtNode& mat = *s.rbt_nodes[3];
  EXPECT_NEAR(glm::length(mat.rbt().t - Vec3(4, 5, 6)), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(glm::dot(mat.rbt().r, q)), 1.0, 1e-9);
  EXPECT_NEAR(glm::length(mat.scale() - Vec3(1, 3, 0.5)), 0.0, 1e-9);
  // A shear is not T R S: refused, naming the node.
  cols[4] = 0.5;  // column 1 gains an x part
  b.doc()["nodes"][1]["matrix"] = cols;
  EXPECT_NE(refusal(b).find("test.gltf: node 'matrix' (node 1): its matrix is not T R S"), std::string::npos)
      << refusal(b);
  // So is a reflection, by a negative scale.
  b.doc()["nodes"][1].erase("matrix");
  b.doc()["nodes"][1]["scale"] = {1, -1, 1};
  EXPECT_NE(refusal(b).find("node 'matrix' (node 1): a scale with one or three negative factors (a reflection)"),
            std::string::npos)
      << refusal(b);
  // A zero scale is read, not refused: it hides what is below (section 10.1's S, kept as the file has it).
  b.doc()["nodes"][1]["scale"] = {0, 0, 0};
  EXPECT_EQ(read(b).rbt_nodes[3]->scale(), Vec3(0.0));
  b.doc()["nodes"][1]["scale"] = {-1, 0, 2};
  EXPECT_EQ(read(b).rbt_nodes[3]->scale(), Vec3(1, 0, 2));
  // Two negative components are no reflection (glTF 2.0 allows them; the determinant is positive): kept as a half
  // turn about the third axis and the magnitudes, the same matrix.
  b.doc()["nodes"][1]["scale"] = {-2, -1, 3};
  b.doc()["nodes"][1]["rotation"] = {q.x, q.y, q.z, q.w};
  const Scene flipped = read(b);
  const SgRbtNode& f = *flipped.rbt_nodes[3];
  EXPECT_NEAR(glm::length(f.scale() - Vec3(2, 1, 3)), 0.0, 1e-12);
  const glm::dmat4 want = glm::mat4_cast(q) * glm::scale(glm::dmat4(1.0), glm::dvec3(-2, -1, 3));
  const glm::dmat4 got = glm::mat4_cast(f.rbt().r) * glm::scale(glm::dmat4(1.0), f.scale());
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(glm::length(glm::dvec3(got[c] - want[c])), 0.0, 1e-12) << c;
}

// glTF's skinning, from the file's own numbers: joint matrix j = inverse(G(mesh node)) G(joint j) IBM_j, and the
// vertex is G(mesh node) sum_k w_k (joint matrix j_k) v.
glm::dvec3 gltf_skinned(const std::vector<glm::dmat4>& global, int mesh_node, const std::vector<int>& joint_nodes,
                        const std::vector<glm::dmat4>& ibm, const glm::dvec3& v, const int (&j)[4],
                        const double (&w)[4]) {
  glm::dmat4 skin(0.0);
  for (int k = 0; k < 4; ++k) {
    const glm::dmat4 joint = glm::inverse(global[static_cast<std::size_t>(mesh_node)]) *
                             global[static_cast<std::size_t>(joint_nodes[static_cast<std::size_t>(j[k])])] *
                             ibm[static_cast<std::size_t>(j[k])];
    skin += w[k] * joint;
  }
  return glm::dvec3(global[static_cast<std::size_t>(mesh_node)] * skin * glm::dvec4(v, 1.0));
}

TEST(GltfScene, SkinnedVerticesFollowGltfsFormulaInAnyPose) {
  GltfBuilder b = skinned_arm();
  Scene s = read(b, true);
  ASSERT_TRUE(s.meshes);
  ASSERT_EQ(s.meshes->instances.size(), 1u);
  const MeshInstance& inst = s.meshes->instances[0];
  EXPECT_EQ(inst.skin, 0);
  // Pose both joints away from rest, and move the mesh's node (which must not move a skinned mesh).
  const std::size_t arm = 2, upper = 3, lower = 4;
  ASSERT_EQ(s.rbt_nodes[upper]->name(), "upper");
  const glm::dquat qu = glm::angleAxis(0.9, glm::dvec3(0, 0, 1)),
                   ql = glm::angleAxis(-1.2, glm::normalize(glm::dvec3(0, 1, 1)));
  s.rbt_nodes[upper]->set_rbt(RigTForm(Vec3(0.2, -0.1, 0.3), qu));
  s.rbt_nodes[lower]->set_rbt(RigTForm(Vec3(1, 0, 0), ql));
  s.rbt_nodes[arm]->set_rbt(RigTForm(Vec3(3, 1, 0)));
  SceneDraws draws;
  collect_scene_draws(s, draws);
  ASSERT_EQ(draws.meshes.size(), 1u);
  ASSERT_EQ(draws.joint_matrices.size(), 2u);
  // The test's own globals: G(arm) = T(3, 1, 0); G(upper) = T(0.2, -0.1, 0.3) R(qu); G(lower) = G(upper) T(1,0,0)
  // R(ql).
  const glm::dmat4 g_arm = glm::translate(glm::dmat4(1.0), glm::dvec3(3, 1, 0));
  const glm::dmat4 g_upper = glm::translate(glm::dmat4(1.0), glm::dvec3(0.2, -0.1, 0.3)) * glm::mat4_cast(qu);
  const glm::dmat4 g_lower = g_upper * glm::translate(glm::dmat4(1.0), glm::dvec3(1, 0, 0)) * glm::mat4_cast(ql);
  const double c = std::cos(M_PI / 6), sn = std::sin(M_PI / 6);
  glm::dmat4 rz30(1.0);
  rz30[0] = {c, sn, 0, 0};
  rz30[1] = {-sn, c, 0, 0};
  const std::vector<glm::dmat4> ibm = {glm::inverse(rz30),
                                       glm::inverse(rz30 * glm::translate(glm::dmat4(1.0), glm::dvec3(1, 0, 0)))};
  const MeshPrimitive& prim = s.meshes->primitives[inst.primitives[0]];
  ASSERT_EQ(prim.vertices.size(), 10u);
  for (const MeshVertex& v : prim.vertices) {
    glm::dmat4 m(0.0);
    for (int k = 0; k < 4; ++k) m += static_cast<double>(v.weights[k]) * glm::dmat4(draws.joint_matrices[v.joints[k]]);
    const glm::dvec3 ours(m * glm::dvec4(v.position[0], v.position[1], v.position[2], 1.0));
    const int j[4] = {static_cast<int>(v.joints[0]), static_cast<int>(v.joints[1]), 0, 0};
    const double w[4] = {v.weights[0], v.weights[1], 0, 0};
    const glm::dvec3 theirs = gltf_skinned({g_arm, g_upper, g_lower}, 0, {1, 2}, ibm,
                                           glm::dvec3(v.position[0], v.position[1], v.position[2]), j, w);
    EXPECT_NEAR(glm::length(ours - theirs), 0.0, 1e-5) << v.position[0] << "," << v.position[1];
  }
  // The pick joint is the largest weight's, the lowest joint index on a tie (the x = 1 pair is half and half).
  EXPECT_EQ(prim.vertices[0].pick_joint, 0u);
  EXPECT_EQ(prim.vertices[4].pick_joint, 0u);
  EXPECT_EQ(prim.vertices[8].pick_joint, 1u);
  EXPECT_EQ(draws.mesh_pick_owner.size(), 2u);
  EXPECT_EQ(draws.mesh_pick_owner[1]->name(), "lower");
}

TEST(GltfScene, TheSkyCameraSeesTheWholeSceneAndTheGroundLiesUnderIt) {
  GltfBuilder b = skinned_arm();
  const Scene s = read(b);
  // In rest every joint matrix is G IBM = the identity (the inverse binds are the rest globals' inverses), so the
  // bar lies where its positions say: x in [0, 2], y in [-0.1, 0.1] (the mesh node's translation does not count).
  const glm::dvec3 lo(0, -0.1, 0), hi(2, 0.1, 0);
  const glm::dvec3 centre = (lo + hi) / 2.0;
  const double r = glm::length(hi - lo) / 2.0;
  EXPECT_NEAR(glm::length(s.sky->rbt().t - (centre + glm::dvec3(0, 0, 2 * r))), 0.0, 1e-5);  // r / sin 30
  EXPECT_EQ(s.sky->rbt().r, Quat(1, 0, 0, 0));
  SceneDraws draws;
  collect_scene_draws(s, draws);
  ASSERT_EQ(draws.items.size(), 1u);  // the ground
  EXPECT_EQ(draws.items[0].shape, ShapeKind::ground);
  EXPECT_NEAR(draws.items[0].model[3].y, lo.y, 1e-6);              // its top at the lowest y
  EXPECT_NEAR(draws.items[0].model[0].x, kGroundHalfSize, 1e-12);  // r < 5: the course's 20 x 20
  EXPECT_EQ(picked_node(s, draws, 1), nullptr);                    // the ground is never picked
}

TEST(GltfScene, CameraNodesAreEyesInTheirGltfOrder) {
  GltfBuilder b("keyframer tests", false);
  b.add("nodes", {{"name", "late"}, {"camera", 0}});
  b.add("nodes", {{"name", "holder"}, {"children", {0, 2}}});
  b.add("nodes", {{"name", "early"}, {"camera", 0}});
  b.add("cameras", {{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}});
  b.doc()["scenes"] = {{{"nodes", {1}}}};
  const Scene s = read(b);
  EXPECT_EQ(s.node_names(), (std::vector<std::string>{"sky", "ground", "holder", "late", "early"}));
  ASSERT_EQ(s.eyes.size(), 3u);
  EXPECT_EQ(view_name(s, 0), "sky");
  EXPECT_EQ(view_name(s, 1), "late");  // glTF node 0
  EXPECT_EQ(view_name(s, 2), "early");
  EXPECT_EQ(view_names(s), "sky, late or early");
}

TEST(GltfScene, MissingNormalsAreFlatAndEightBitIndicesAreRead) {
  GltfBuilder b = textured_quad();
  b.doc()["meshes"][0]["primitives"][0]["attributes"].erase("NORMAL");
  const Scene s = read(b);
  const MeshPrimitive& p = s.meshes->primitives[0];
  ASSERT_EQ(p.vertices.size(), 6u);  // one vertex a corner of each triangle
  for (const MeshVertex& v : p.vertices)
    EXPECT_EQ(glm::vec3(v.normal[0], v.normal[1], v.normal[2]), glm::vec3(0, 0, 1));
  ASSERT_EQ(s.meshes->images.size(), 1u);
  EXPECT_EQ(s.meshes->images[0].width, 2);
  EXPECT_EQ(std::vector<std::uint8_t>(s.meshes->images[0].rgba.begin(), s.meshes->images[0].rgba.begin() + 4),
            (std::vector<std::uint8_t>{255, 0, 0, 255}));
  EXPECT_EQ(s.meshes->materials[0].colour, glm::vec4(0.5f, 1, 1, 1));
  EXPECT_TRUE(s.meshes->materials[0].nearest);
}

// Every index width and none; 8-bit joints with normalised 8-bit weights; names in any UTF-8, quotes included, kept
// as they are and written to JSON and read back.
TEST(GltfScene, IndexWidthsJointWidthsWeightKindsAndNamesAsTheyAre) {
  for (const int width : {kGlUbyte, kGlUshort, kGlUint, 0}) {
    GltfBuilder b = textured_quad();
    const std::vector<std::uint32_t> idx = {0, 1, 2, 0, 2, 3};
    if (width == 0) {
      b.doc()["meshes"][0]["primitives"][0].erase("indices");
      // Without indices the vertices are the triangles: the first three corners, one triangle.
      for (std::size_t a = 0; a < 3; ++a) b.doc()["accessors"][a]["count"] = 3;
    } else {
      std::vector<std::uint8_t> bytes;
      if (width == kGlUbyte) bytes = {0, 1, 2, 0, 2, 3};
      if (width == kGlUshort) bytes = int_bytes(std::vector<std::uint16_t>(idx.begin(), idx.end()));
      if (width == kGlUint) bytes = int_bytes(idx);
      const int view = b.view(bytes);
      b.doc()["accessors"][3] = {{"bufferView", view}, {"componentType", width}, {"count", 6}, {"type", "SCALAR"}};
    }
    const Scene s = parse_gltf_scene(b.gltf(), "test.gltf");
    const MeshPrimitive& p = s.meshes->primitives[0];
    EXPECT_EQ(p.indices.size(), width == 0 ? 3u : 6u) << width;
    if (width) {
      EXPECT_EQ(p.indices, idx) << width;
    }
  }
  GltfBuilder arm = skinned_arm();
  // JOINTS_0 as 8-bit, WEIGHTS_0 as normalised 8-bit (255 is 1): the x = 1 pair 128 / 127.
  std::vector<std::uint8_t> joints, weights;
  for (int i = 0; i < 10; ++i) {
    const int x2 = (i / 2);  // x = 0, 0.5, 1, 1.5, 2
    joints.insert(joints.end(), {0, 1, 0, 0});
    const std::uint8_t lower = x2 < 2 ? 0 : x2 > 2 ? 255 : 127;
    weights.insert(weights.end(), {static_cast<std::uint8_t>(255 - lower), lower, 0, 0});
  }
  arm.doc()["accessors"][2] = {
      {"bufferView", arm.view(joints)}, {"componentType", kGlUbyte}, {"count", 10}, {"type", "VEC4"}};
  arm.doc()["accessors"][3] = {{"bufferView", arm.view(weights)},
                               {"componentType", kGlUbyte},
                               {"normalized", true},
                               {"count", 10},
                               {"type", "VEC4"}};
  arm.doc()["nodes"][2]["name"] = "bras \"gauche\" \u00e9";
  const Scene s = parse_gltf_scene(arm.glb(), "test.glb");
  const MeshPrimitive& p = s.meshes->primitives[0];
  EXPECT_EQ(p.vertices[4].weights[0], 128.0f / 255.0f);
  EXPECT_EQ(p.vertices[4].pick_joint, 0u);  // 128 against 127: upper
  EXPECT_EQ(p.vertices[9].joints[1], 1u);
  EXPECT_EQ(p.vertices[9].pick_joint, 1u);
  EXPECT_EQ(s.rbt_nodes[4]->name(), "bras \"gauche\" \u00e9");
  Animation a;
  a.keyframes = {frame_from_scene(s.rbt_nodes)};
  const std::string text = format_animation(a, s.node_names(), AnimationFormat::json);
  EXPECT_EQ(parse_animation(text, "names.json", s.node_names()).keyframes.size(), 1u);
}

// A JPEG base colour texture (tests/data/orange8.jpg: 8 x 8 of sRGB #c04020, made by ImageMagick's
// `convert -size 8x8 xc:'#c04020' -quality 100`), decoded to its pixels.
TEST(GltfScene, AJpegTextureIsDecoded) {
  GltfBuilder b = textured_quad();
  std::ifstream in(std::string(KEYFRAMER_TEST_DATA) + "/data/orange8.jpg", std::ios::binary);
  const std::vector<std::uint8_t> jpeg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(jpeg.size(), 100u);
  b.doc()["images"][0] = {{"bufferView", b.view(jpeg)}, {"mimeType", "image/jpeg"}};
  const Scene s = parse_gltf_scene(b.glb(), "jpeg.glb");
  const MeshImage& image = s.meshes->images.at(0);
  ASSERT_EQ(image.width, 8);
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    EXPECT_NEAR(image.rgba[i], 0xc0, 3);
    EXPECT_NEAR(image.rgba[i + 1], 0x40, 3);
    EXPECT_NEAR(image.rgba[i + 2], 0x20, 3);
    EXPECT_EQ(image.rgba[i + 3], 255);
  }
}

// Textures are decoded by libpng and libjpeg-turbo, never by tinygltf's stb_image, and a broken one is one line
// naming the image: a PNG cut short, bytes that are no image, an image's buffer view past its buffer's end (which
// tinygltf does not check: fuzz_scene found stb reading past the buffer, tests/fuzz/regressions/scene).
TEST(GltfScene, ABrokenTextureIsOneLineNamingTheImage) {
  GltfBuilder good = textured_quad();
  const auto view = good.doc()["images"][0]["bufferView"].get<std::size_t>();
  const std::size_t png_size = good.doc()["bufferViews"][view]["byteLength"].get<std::size_t>();
  auto broken = [&](const std::function<void(GltfBuilder&)>& edit) {
    GltfBuilder b = textured_quad();
    edit(b);
    try {
      parse_gltf_scene(b.glb(), "tex.glb");
    } catch (const SceneFileError& e) {
      return std::string(e.what());
    }
    return std::string("(read without a word)");
  };
  const std::string cut = broken([&](GltfBuilder& b) { b.doc()["bufferViews"][view]["byteLength"] = png_size / 2; });
  EXPECT_EQ(cut.rfind("tex.glb: image (image 0): PNG: ", 0), 0u) << cut;
  const std::string junk =
      broken([&](GltfBuilder& b) { b.doc()["images"][0]["bufferView"] = b.view(std::vector<std::uint8_t>(64, 0x42)); });
  EXPECT_EQ(junk, "tex.glb: image (image 0): not a PNG or JPEG image");
  const std::string past = broken([&](GltfBuilder& b) { b.doc()["bufferViews"][view]["byteLength"] = 1 << 20; });
  EXPECT_EQ(
      past.rfind("tex.glb: image (image 0): buffer view " + std::to_string(view) + " runs past the end of buffer 0", 0),
      0u)
      << past;
  for (const std::string& m : {cut, junk, past}) EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  // A grey PNG with 16 bits a channel comes out as 8-bit RGBA (libpng converts).
  GltfBuilder grey = textured_quad();
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = png.height = 2;
  png.format = PNG_FORMAT_LINEAR_Y;  // 16-bit linear grey
  const std::uint16_t levels[4] = {0, 65535, 65535, 0};
  std::vector<std::uint8_t> bytes(1024);
  png_alloc_size_t written = bytes.size();
  ASSERT_TRUE(png_image_write_to_memory(&png, bytes.data(), &written, 0, levels, 0, nullptr)) << png.message;
  bytes.resize(written);
  grey.doc()["images"][0]["bufferView"] = grey.view(bytes);
  const Scene s = parse_gltf_scene(grey.glb(), "grey.glb");
  const std::vector<std::uint8_t> want = {0, 0, 0, 255, 255, 255, 255, 255, 255, 255, 255, 255, 0, 0, 0, 255};
  EXPECT_EQ(s.meshes->images.at(0).rgba, want);
}

// Triangle strips and fans are triangles: drawn as the lists glTF's formulas make of them (3.7.2.1).
TEST(GltfScene, StripsAndFansBecomeTheTrianglesTheSpecSays) {
  for (const auto& [mode, want] : {std::pair{5, std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2}},
                                   std::pair{6, std::vector<std::uint32_t>{1, 2, 0, 2, 3, 0}}}) {
    GltfBuilder b = textured_quad();
    b.doc()["meshes"][0]["primitives"][0]["mode"] = mode;
    b.doc()["meshes"][0]["primitives"][0].erase("indices");  // vertices 0, 1, 2, 3 in order
    const Scene s = read(b);
    EXPECT_EQ(s.meshes->primitives.at(0).indices, want) << "mode " << mode;
  }
}

// More than four joints a vertex (a WEIGHTS_1 with any weight) would be drawn wrong: refused in one line, naming
// the vertex; a WEIGHTS_1 of zeros changes nothing and is read.
TEST(GltfScene, AFifthJointIsRefusedInOneLineUnlessItsWeightsAreZero) {
  for (const float weight : {0.0f, 0.25f}) {
    GltfBuilder b = textured_quad();
    const std::vector<float> w = {0, 0, 0, 0, 0, 0, 0, 0, 0, weight, 0, 0, 0, 0, 0, 0};
    const int view = b.view(float_bytes(w));
    const int accessor =
        b.add("accessors", {{"bufferView", view}, {"componentType", kGlFloat}, {"count", 4}, {"type", "VEC4"}});
    b.doc()["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_1"] = accessor;
    if (weight == 0.0f) {
      EXPECT_NO_THROW((void)read(b));
    } else {
      const std::string why = refusal(b);
      EXPECT_NE(why.find("primitive 0 WEIGHTS_1: vertex 2 has more than four joints"), std::string::npos) << why;
      EXPECT_EQ(why.find('\n'), std::string::npos);
    }
  }
}

TEST(GltfScene, WhatIsNotDrawnIsRefusedInOneLine) {
  auto one_line = [](const std::string& s) { return s.find('\n') == std::string::npos; };
  {
    GltfBuilder b = textured_quad();
    b.doc()["meshes"][0]["primitives"][0]["mode"] = 1;
    const std::string why = refusal(b);
    EXPECT_NE(why.find("test.gltf: mesh (mesh 0), primitive 0: mode 1 (LINES): only triangles (lists, strips, fans) "
                       "are drawn"),
              std::string::npos)
        << why;
    EXPECT_TRUE(one_line(why));
  }
  {
    GltfBuilder b = textured_quad();
    b.doc()["meshes"][0]["primitives"][0]["targets"] = {{{"POSITION", 0}}};
    EXPECT_NE(refusal(b).find("primitive 0: 1 morph targets: not drawn"), std::string::npos) << refusal(b);
  }
  {
    GltfBuilder b = textured_quad();
    b.doc()["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    b.doc()["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    EXPECT_NE(refusal(b).find("test.gltf: requires KHR_draco_mesh_compression, which Keyframer does not draw"),
              std::string::npos)
        << refusal(b);
  }
  {
    GltfBuilder b = skinned_arm();
    b.doc()["skins"][0]["joints"] = {1};  // the weights name joint 1 of a skin with 1
    b.doc()["skins"][0].erase("inverseBindMatrices");
    EXPECT_NE(refusal(b).find("node 'arm' (node 0): a vertex names joint 1 of a skin with 1"), std::string::npos)
        << refusal(b);
  }
  {
    GltfBuilder b = textured_quad();
    b.doc()["accessors"][3]["count"] = 7;  // indices past their buffer view
    EXPECT_NE(refusal(b).find("primitive 0 indices: 7 elements run past the end"), std::string::npos) << refusal(b);
  }
  {
    GltfBuilder b = textured_quad();
    b.doc()["nodes"][0]["children"] = {0};  // a cycle
    EXPECT_NE(refusal(b).find("test.gltf: "), std::string::npos);
    EXPECT_TRUE(one_line(refusal(b)));
  }
  EXPECT_THROW(parse_gltf_scene("{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [", "broken.gltf"), SceneFileError);
  EXPECT_THROW(read_gltf_scene("no/such/file.glb"), SceneFileError);
}

TEST(GltfScene, TheRobotSceneIsOneSceneAmongOthers) {
  const Scene robots = make_robot_scene();
  EXPECT_TRUE(robots.robots());
  EXPECT_EQ(robots.rbt_nodes.size(), kRbtNodeCount);
  EXPECT_FALSE(robots.meshes);
  EXPECT_EQ(view_names(robots), "sky, robot1 or robot2");
  EXPECT_EQ(trail_roots(robots), (std::vector<std::size_t>{2, 12}));
  Scene copy = robots.clone();
  copy.rbt_nodes[5]->set_rbt(RigTForm(Vec3(9, 9, 9)));
  EXPECT_NE(robots.rbt_nodes[5]->rbt().t, Vec3(9, 9, 9));  // a clone's nodes are its own
  EXPECT_EQ(copy.eyes[1], copy.robot1.get());
}

std::string refusal_within(GltfBuilder& b, const SceneBudget& budget) {
  try {
    parse_gltf_scene(b.gltf(), "test.gltf", budget);
  } catch (const SceneFileError& e) {
    return e.what();
  }
  return "(read without a word)";
}

// The budgets (docs/formats.md, "Limits"), each tried small: the meshes' vertices and indices as drawn (a mesh once
// however many nodes draw it; a primitive without normals one vertex an index; a strip as a list), the pixels of
// the textures a drawn material uses, the joint matrices a frame; each refusal one line naming what and the limit.
TEST(GltfScene, EachBudgetIsALimitRefusedInOneLine) {
  GltfBuilder quad = textured_quad();  // 4 vertices, 6 indices, a 2 x 2 texture
  quad.add("nodes", {{"name", "again"}, {"mesh", 0}});
  quad.doc()["scenes"] = {{{"nodes", {0, 1}}}};
  SceneBudget b;
  b.vertices = 4;
  b.indices = 6;
  b.pixels = 4;
  EXPECT_EQ(refusal_within(quad, b), "(read without a word)");  // the mesh counts once for its two nodes
  b.vertices = 3;
  EXPECT_EQ(refusal_within(quad, b),
            "test.gltf: mesh (mesh 0), primitive 0: the meshes hold more than 3 vertices in all (as drawn): more than "
            "Keyframer draws");
  b.vertices = 4;
  b.indices = 5;
  EXPECT_NE(refusal_within(quad, b).find("primitive 0: the meshes hold more than 5 indices in all (as drawn)"),
            std::string::npos);
  b.indices = 6;
  b.pixels = 3;
  EXPECT_EQ(refusal_within(quad, b),
            "test.gltf: image (image 0): the textures hold more than 3 pixels in all: more than Keyframer draws");
  // Without normals each of the 6 indices is a vertex of its own: 6 against a budget of 5.
  b.pixels = 4;
  b.vertices = 5;
  quad.doc()["meshes"][0]["primitives"][0]["attributes"].erase("NORMAL");
  EXPECT_NE(refusal_within(quad, b).find("more than 5 vertices in all (as drawn)"), std::string::npos);
  // A strip of 4 indices is 2 triangles, 6 list indices.
  quad.doc()["meshes"][0]["primitives"][0]["mode"] = 5;
  b.vertices = 100;
  b.indices = 5;
  EXPECT_NE(refusal_within(quad, b).find("more than 5 indices in all (as drawn)"), std::string::npos);
  // Joint matrices: the arm's skin has 2 joints.
  GltfBuilder arm = skinned_arm();
  SceneBudget j;
  j.joint_matrices = 2;
  EXPECT_EQ(refusal_within(arm, j), "(read without a word)");
  j.joint_matrices = 1;
  EXPECT_NE(refusal_within(arm, j).find("test.gltf: more than 1 joint matrices a frame"), std::string::npos);
  // The defaults are well above the largest of Khronos' sample scenes.
  const SceneBudget d;
  EXPECT_EQ(d.vertices, 16'000'000u);
  EXPECT_EQ(d.indices, 48'000'000u);
  EXPECT_EQ(d.pixels, std::size_t{1} << 28);
  EXPECT_EQ(d.joint_matrices, 1'000'000u);
}

// Only the images a drawn material uses are decoded: an image nothing draws is never decoded (its bytes may be
// anything), and one a drawn material uses is refused in one line when it cannot be.
TEST(GltfScene, OnlyTheImagesADrawnMaterialUsesAreDecoded) {
  GltfBuilder quad = textured_quad();
  const std::string junk = "not an image at all";
  const int view = quad.view(std::vector<std::uint8_t>(junk.begin(), junk.end()));
  quad.add("images", {{"bufferView", view}, {"mimeType", "image/png"}});    // image 1: used by nothing
  quad.add("images", {{"uri", "data:image/png;base64,bm90IGFuIGltYWdl"}});  // image 2: nor this
  const Scene s = read(quad);
  ASSERT_EQ(s.meshes->images.size(), 3u);
  EXPECT_EQ(s.meshes->images[0].width, 2);
  EXPECT_TRUE(s.meshes->images[1].rgba.empty());
  EXPECT_TRUE(s.meshes->images[2].rgba.empty());
  quad.doc()["textures"][0]["source"] = 2;  // now drawn
  EXPECT_NE(refusal(quad).find("test.gltf: image (image 2): not a PNG or JPEG image"), std::string::npos)
      << refusal(quad);
}

// External buffers and images are found relative to the glTF file only, never in the working folder.
TEST(GltfScene, ExternalFilesAreFoundRelativeToTheFileOnly) {
  namespace fs = std::filesystem;
  GltfBuilder b = textured_quad();
  const fs::path dir = fs::path(KEYFRAMER_TEST_OUTPUT_DIR) / "external_files";
  fs::remove_all(dir);
  fs::create_directories(dir / "sub");
  const std::string text = b.gltf_external(dir / "sub", "quad.bin");
  std::ofstream(dir / "sub" / "quad.gltf") << text;
  EXPECT_EQ(read_gltf_scene((dir / "sub" / "quad.gltf").string()).meshes->images.at(0).width, 2);
  // The same buffer only in the working folder: not found.
  const fs::path here = fs::current_path() / "kf_working_folder_only.bin";
  fs::copy_file(dir / "sub" / "quad.bin", here, fs::copy_options::overwrite_existing);
  nlohmann::json doc = nlohmann::json::parse(text);
  doc["buffers"][0]["uri"] = "kf_working_folder_only.bin";
  std::ofstream(dir / "sub" / "cwd.gltf") << doc.dump();
  std::string said = "(read without a word)";
  try {
    read_gltf_scene((dir / "sub" / "cwd.gltf").string());
  } catch (const SceneFileError& e) {
    said = e.what();
  }
  fs::remove(here);
  EXPECT_NE(said.find("cwd.gltf: not a readable glTF file"), std::string::npos) << said;
  // A folder is no file.
  doc["buffers"][0]["uri"] = ".";
  std::ofstream(dir / "sub" / "dot.gltf") << doc.dump();
  EXPECT_THROW(read_gltf_scene((dir / "sub" / "dot.gltf").string()), SceneFileError);
}

// Layouts other tools write. Several scenes: only the default one's skins matter (another scene's skin, whose joints
// are not in this one, is not read). A mesh that a skinned node and an unskinned node both draw: the skinned one
// keeps its skinning, the other draws a rigid copy.
TEST(GltfScene, AnotherScenesSkinAndAMeshSharedSkinnedAndUnskinnedAreRead) {
  GltfBuilder b = skinned_arm();
  // Node 3 "statue" draws the arm's mesh without a skin; node 4 "other" is a joint of skin 1, in scene 1 only.
  b.add("nodes", {{"name", "statue"}, {"mesh", 0}, {"translation", {0, 3, 0}}});
  b.add("nodes", {{"name", "other"}});
  b.add("nodes", {{"name", "other_mesh"}, {"mesh", 0}, {"skin", 1}});
  b.add("skins", {{"joints", {4, 4}}});
  b.doc()["scenes"] = {{{"nodes", {0, 1, 3}}}, {{"nodes", {4, 5}}}};
  b.doc()["scene"] = 0;
  const Scene s = read(b);
  const MeshSet& set = *s.meshes;
  ASSERT_EQ(set.instances.size(), 2u);
  const MeshInstance& arm = set.instances[0];
  const MeshInstance& statue = set.instances[1];
  EXPECT_EQ(arm.skin, 0);
  EXPECT_EQ(statue.skin, -1);
  EXPECT_NE(arm.primitives, statue.primitives);  // the statue's are a copy
  // The skinned instance keeps the lower joint's weights; the copy has every vertex on matrix 0.
  bool lower = false;
  for (const MeshVertex& v : set.primitives[arm.primitives[0]].vertices)
    lower = lower || (v.joints[1] == 1 && v.weights[1] > 0);
  EXPECT_TRUE(lower);
  for (const MeshVertex& v : set.primitives[statue.primitives[0]].vertices) {
    EXPECT_EQ(v.joints[0] + v.joints[1] + v.joints[2] + v.joints[3], 0u);
    EXPECT_EQ(v.weights[0], 1.0f);
  }
  EXPECT_TRUE(set.skins.at(1).joints.empty());  // scene 1's skin: not read
  // Drawn, the statue is the bar as it rests (x 0 .. 2 at y 3), the arm as its skin poses it.
  SceneDraws draws;
  collect_scene_draws(s, draws);
  EXPECT_EQ(draws.meshes.size(), 2u);
}

}  // namespace
}  // namespace kf::test
