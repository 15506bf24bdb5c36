#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include "engine/anim/animation_file.h"
#include "engine/scene/robot_scene.h"
#include "test_util.h"

namespace kf {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string>& names() {
  static const std::vector<std::string> n = make_robot_scene().node_names();
  return n;
}

Animation random_animation(int frames, unsigned seed) {
  std::mt19937_64 rng(seed);
  Animation anim;
  for (int f = 0; f < frames; ++f) {
    Frame frame;
    for (std::size_t i = 0; i < kRbtNodeCount; ++i) {
      frame.push_back(RigTForm(test::random_vec(rng, 1e3), test::random_unit_quat(rng)));
    }
    anim.keyframes.push_back(frame);
  }
  return anim;
}

void expect_same_bits(const Animation& a, const Animation& b) {
  ASSERT_EQ(a.keyframes.size(), b.keyframes.size());
  EXPECT_EQ(a.timing, b.timing);
  for (std::size_t f = 0; f < a.keyframes.size(); ++f) {
    for (std::size_t i = 0; i < kRbtNodeCount; ++i) {
      const RigTForm &x = a.keyframes[f][i], &y = b.keyframes[f][i];
      for (int k = 0; k < 3; ++k) EXPECT_EQ(std::memcmp(&x.t[k], &y.t[k], sizeof(double)), 0);
      for (int k = 0; k < 4; ++k) EXPECT_EQ(std::memcmp(&x.r[k], &y.r[k], sizeof(double)), 0);
    }
  }
}

std::string replace_first_for_test(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  if (pos == std::string::npos) throw std::logic_error("test setup: '" + from + "' not found");
  return s.replace(pos, from.size(), to);
}

class AnimationFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("keyframer_anim_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  static std::string slurp(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static void spit(const std::string& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }
  // `text` written to bad.json and read: the reader's one line, or "" when it read the file.
  std::string refusal(const std::string& text) const {
    spit(path("bad.json"), text);
    try {
      (void)read_animation_file(path("bad.json"), names());
    } catch (const AnimationFileError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(AnimationFileTest, JsonRoundTripIsBitExact) {
  Animation anim = random_animation(5, 11);
  anim.steps_per_segment = 77;
  anim.interpolation = Interpolation::catmull_rom;
  write_animation_file(path("a.json"), anim, names());
  const Animation back = read_animation_file(path("a.json"), names());
  expect_same_bits(anim, back);
  EXPECT_EQ(back.steps_per_segment, 77);
  EXPECT_EQ(back.interpolation, Interpolation::catmull_rom);
}

// Other spellings than ours read as the same numbers: fields swapped, exponents, integers, spaces, an unknown field
// (skipped), escapes in a key.
TEST_F(AnimationFileTest, OtherSpellingsOfTheSameDocumentReadTheSame) {
  Animation anim = random_animation(6, 31);
  anim.steps_per_segment = 33;
  std::string text = format_animation(anim, names(), AnimationFormat::json);
  const auto start = text.find("{\"t\": [");
  text.replace(start, text.find("]}", start) + 2 - start, "{ \"q\" : [2E0, 0, 0, 0],\t\"t\": [1.5e-3, -0.0, 12] }");
  const Animation plain = parse_animation(text, "plain.json", names());
  const std::string other = replace_first_for_test(
      replace_first_for_test(text, "\"version\": 1,", "\"version\": 1, \"comment\": {\"x\": [1, [2]]},"),
      "\"steps_per_segment\"", "\"steps_per_\\u0073egment\"");
  expect_same_bits(plain, parse_animation(other, "other.json", names()));
  EXPECT_EQ(plain.steps_per_segment, 33);
  EXPECT_EQ(plain.keyframes[0][0].t.x, 1.5e-3);
  EXPECT_TRUE(std::signbit(plain.keyframes[0][0].t.y));
  EXPECT_EQ(plain.keyframes[0][0].r, Quat(1, 0, 0, 0));  // normalised
}

TEST_F(AnimationFileTest, ALongFileReadsBackBitExact) {
  const Animation anim = random_animation(800, 19);
  write_animation_file(path("long.json"), anim, names());
  ASSERT_GT(fs::file_size(path("long.json")), std::size_t{1} << 20);
  expect_same_bits(anim, read_animation_file(path("long.json"), names()));
}

// Numbers JSON does not allow are refused, in one line at the number's place; "-0" and "-0.0" keep the sign (as
// JSON.parse has them).
TEST_F(AnimationFileTest, NumbersJsonDoesNotAllowAreRefusedAtTheirPlace) {
  const std::string text = format_animation(random_animation(1, 23), names(), AnimationFormat::json);
  const auto at = text.find("\"t\": [") + 6;
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < at; ++i) text[i] == '\n' ? (++line, col = 1) : ++col;
  const std::string place = ":" + std::to_string(line) + ":" + std::to_string(col) + ": not valid JSON";
  for (const char* spelling : {"01", "1.", "1.e5", "-inf", "nan", "+1", ".5", "-", "1e", "1e999", "-1e400"}) {
    std::string bad = text;
    bad.replace(at, bad.find(',', at) - at, spelling);
    try {
      parse_animation(bad, "bad.json", names());
      ADD_FAILURE() << spelling << " was read";
    } catch (const AnimationFileError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("bad.json" + place, 0), 0u) << spelling << ": " << e.what();
    }
  }
  for (const char* spelling : {"-0", "-0.0", "-0e0"}) {
    std::string t = text;
    t.replace(at, t.find(',', at) - at, spelling);
    EXPECT_TRUE(std::signbit(parse_animation(t, "t.json", names()).keyframes[0][0].t.x)) << spelling;
  }
}

// The nesting rule holds inside fields the reader skips: a note 10 levels deep is skipped, one deeper than 16 levels
// is refused at its 17th bracket, in a field of the top level, of a keyframe and of an RBT.
TEST_F(AnimationFileTest, DeepNestingInASkippedFieldIsRefusedAtItsBracket) {
  const std::string text = format_animation(random_animation(1, 3), names(), AnimationFormat::json);
  const auto nest = [](int levels) {
    return std::string(static_cast<std::size_t>(levels), '[') + std::string(static_cast<std::size_t>(levels), ']');
  };
  for (const auto& [anchor, above] :
       {std::pair{std::string("\"version\": 1,"), 1}, std::pair{std::string("{\"rbts\": ["), 3},
        std::pair{std::string("{\"t\": ["), 5}}) {
    const auto at = text.find(anchor);
    ASSERT_NE(at, std::string::npos) << anchor;
    const std::size_t insert = anchor[0] == '{' ? at + 1 : at + anchor.size();
    const std::string shallow = std::string(text).insert(
        insert, anchor[0] == '{' ? "\"note\": " + nest(10) + ", " : " \"note\": " + nest(10) + ",");
    EXPECT_NO_THROW(parse_animation(shallow, "shallow.json", names())) << anchor;
    const std::string prefix = anchor[0] == '{' ? "\"note\": " : " \"note\": ";
    const std::string deep = std::string(text).insert(insert, prefix + nest(20) + (anchor[0] == '{' ? ", " : ","));
    // The 17th level is bracket number 17 - above of the note.
    const std::size_t bracket = insert + prefix.size() + static_cast<std::size_t>(kMaxJsonDepth - above);
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i < bracket; ++i) deep[i] == '\n' ? (++line, col = 1) : ++col;
    try {
      parse_animation(deep, "deep.json", names());
      ADD_FAILURE() << anchor << ": read";
    } catch (const AnimationFileError& e) {
      EXPECT_EQ(std::string(e.what()),
                "deep.json:" + std::to_string(line) + ":" + std::to_string(col) + ": JSON nested deeper than 16 levels")
          << anchor;
    }
  }
}

// A field given twice is refused rather than one of the two silently kept.
TEST_F(AnimationFileTest, AFieldGivenTwiceIsRefused) {
  const std::string text = format_animation(random_animation(1, 3), names(), AnimationFormat::json);
  const std::string twice = replace_first_for_test(text, "\"version\": 1,", "\"version\": 1, \"version\": 1,");
  EXPECT_THROW(
      {
        try {
          parse_animation(twice, "twice.json", names());
        } catch (const AnimationFileError& e) {
          EXPECT_NE(std::string(e.what()).find("twice.json: at version: the field appears twice"), std::string::npos)
              << e.what();
          throw;
        }
      },
      AnimationFileError);
}

// Every field the reader knows, at the top and in a keyframe, is refused when given twice, naming it; the reader
// never keeps the first or the last of two (issue: "steps_per_segment" twice played with the second).
TEST_F(AnimationFileTest, EveryKnownFieldGivenTwiceIsRefusedNamingIt) {
  const std::string text = format_animation(random_animation(4, 5), names(), AnimationFormat::json);
  struct Case {
    std::string field, where;
  };
  const Case top[] = {{"\"steps_per_segment\": 10, \"steps_per_segment\": 20", "steps_per_segment"},
                      {"\"interpolation\": \"linear\", \"interpolation\": \"catmull_rom\"", "interpolation"},
                      {"\"playback_mode\": \"loop\", \"playback_mode\": \"once\"", "playback_mode"},
                      {"\"range\": [0, 1], \"range\": [0, 1]", "range"},
                      {"\"scene\": \"a.glb\", \"scene\": \"b.glb\"", "scene"}};
  for (const Case& c : top) {
    const std::string twice = replace_first_for_test(text, "\"version\": 1,", "\"version\": 1, " + c.field + ",");
    EXPECT_EQ(refusal(twice), path("bad.json") + ": at " + c.where + ": the field appears twice") << c.field;
  }
  for (const std::string field : {"\"steps\": 5, \"steps\": 6", "\"ease\": \"in\", \"ease\": \"out\""}) {
    const std::string twice = replace_first_for_test(text, "}]}", "}], " + field + "}");  // keyframe 0's end
    const std::string why = refusal(twice);
    EXPECT_NE(why.find("the field appears twice"), std::string::npos) << field << ": " << why;
    EXPECT_NE(why.find("keyframes[0]."), std::string::npos) << why;
  }
}

TEST_F(AnimationFileTest, NegativeZeroKeepsItsSign) {
  Animation anim = random_animation(1, 5);
  RigTForm signed_zero = anim.keyframes[0][3];
  signed_zero.t.y = -0.0;
  anim.keyframes[0].set(3, signed_zero);
  for (const char* file : {"z.json", "z.txt"}) {
    write_animation_file(path(file), anim, names());
    expect_same_bits(anim, read_animation_file(path(file), names()));
  }
}

TEST_F(AnimationFileTest, ClassicRoundTripIsBitExact) {
  const Animation anim = random_animation(4, 12);
  write_animation_file(path("a.txt"), anim, names());
  EXPECT_EQ(slurp(path("a.txt")).substr(0, 5), "4 22\n");
  expect_same_bits(anim, read_animation_file(path("a.txt"), names()));
}

TEST_F(AnimationFileTest, FormatIsChosenByContentWhenReading) {
  const Animation anim = random_animation(2, 13);
  write_animation_file(path("classic.txt"), anim, names());
  fs::copy_file(path("classic.txt"), path("classic_named.json"));
  expect_same_bits(anim, read_animation_file(path("classic_named.json"), names()));
}

TEST_F(AnimationFileTest, ZeroFramesLoadsAsEmpty) {
  spit(path("z.txt"), "0 22\n");
  EXPECT_TRUE(read_animation_file(path("z.txt"), names()).keyframes.empty());
  write_animation_file(path("z.json"), Animation{}, names());
  EXPECT_TRUE(read_animation_file(path("z.json"), names()).keyframes.empty());
}

TEST_F(AnimationFileTest, QuaternionsAreNormalised) {
  std::string text = "1 22\n";
  for (int i = 0; i < 22; ++i) text += "0 0 0 2 0 0 0\n";
  spit(path("n.txt"), text);
  const Animation anim = read_animation_file(path("n.txt"), names());
  EXPECT_EQ(anim.keyframes[0][5].r, Quat(1, 0, 0, 0));
}

// Found by fuzz_classic: components whose squares overflow (or underflow) still normalise to a unit
// quaternion, and a truly zero one is still refused.
TEST_F(AnimationFileTest, HugeAndTinyQuaternionsNormalise) {
  for (const char* q : {"3e300 0 0 4e300", "3e-200 0 0 4e-200", "1e308 1e308 1e308 1e308"}) {
    std::string text = "1 22\n0 0 0 " + std::string(q) + "\n";
    for (int i = 1; i < 22; ++i) text += "0 0 0 1 0 0 0\n";
    spit(path("q.txt"), text);
    const Quat r = read_animation_file(path("q.txt"), names()).keyframes[0][0].r;
    EXPECT_NEAR(glm::length(r), 1.0, 1e-15) << q;
  }
  const Quat r = [&] {
    std::string text = "1 22\n0 0 0 3e300 0 0 4e300\n";
    for (int i = 1; i < 22; ++i) text += "0 0 0 1 0 0 0\n";
    spit(path("q.txt"), text);
    return read_animation_file(path("q.txt"), names()).keyframes[0][0].r;
  }();
  EXPECT_NEAR(r.w, 0.6, 1e-15);
  EXPECT_NEAR(r.z, 0.8, 1e-15);
}

TEST_F(AnimationFileTest, AtomicWriteFailureLeavesTheOldFileAndNoTemporary) {
  const Animation old_anim = random_animation(2, 14);
  write_animation_file(path("keep.json"), old_anim, names());
  const std::string before = slurp(path("keep.json"));
  WriteOptions fault;
  fault.fail_after_bytes = 100;
  EXPECT_THROW(write_animation_file(path("keep.json"), random_animation(3, 15), names(), fault), AnimationFileError);
  EXPECT_EQ(slurp(path("keep.json")), before);
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir_)) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 1);
}

TEST_F(AnimationFileTest, WriteIntoMissingFolderFailsCleanly) {
  try {
    write_animation_file(path("no/such/dir/a.json"), random_animation(1, 1), names());
    FAIL() << "expected an error";
  } catch (const AnimationFileError& e) {
    EXPECT_NE(std::string(e.what()).find("a.json"), std::string::npos);
  }
}

TEST_F(AnimationFileTest, MissingFileNamesIt) {
  try {
    read_animation_file(path("absent.json"), names());
    FAIL();
  } catch (const AnimationFileError& e) {
    EXPECT_NE(std::string(e.what()).find("absent.json: cannot open"), std::string::npos) << e.what();
  }
}

// ---- malformed input: each gives one line naming the file, the position and the problem ----

struct BadCase {
  const char* name;
  std::string text;
  std::string expect;  // a fragment of the message, after the file name
};

std::string valid_json() { return format_animation(random_animation(2, 21), names(), AnimationFormat::json); }
std::string valid_classic() { return format_animation(random_animation(2, 22), names(), AnimationFormat::classic); }

std::string replace_first(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  if (pos == std::string::npos) throw std::logic_error("test setup: '" + from + "' not found");
  return s.replace(pos, from.size(), to);
}

std::string first_lines(const std::string& s, int n) {
  std::size_t pos = 0;
  for (int i = 0; i < n; ++i) pos = s.find('\n', pos) + 1;
  return s.substr(0, pos);
}

std::string rbt_line(const std::string& nums) { return nums + "\n"; }

std::string classic_with(int frames, const std::string& first_rbt) {
  std::string s = std::to_string(frames) + " 22\n" + first_rbt;
  for (int i = 1; i < 22 * frames; ++i) s += "0 0 0 1 0 0 0\n";
  return s;
}

std::vector<BadCase> bad_cases() {
  const std::string j = valid_json();
  std::string nested(40, '[');
  return {
      {"empty", "", ":1: the file is empty"},
      {"whitespace_only", "  \n\n ", "the file is empty"},
      {"truncated_json", j.substr(0, j.size() / 2), "not valid JSON"},
      {"not_json", "{\"format\": keyframer}", ":1:12: not valid JSON"},
      {"json_not_object", "[1, 2]", "expected an object, found an array"},
      {"wrong_format", replace_first(j, "keyframer-animation", "other-tool"), "at format: not a keyframer-animation"},
      {"wrong_version", replace_first(j, "\"version\": 1", "\"version\": 2"), "version 2 is not supported"},
      {"version_string", replace_first(j, "\"version\": 1", "\"version\": \"1\""), "at version: expected an integer"},
      {"missing_keyframes", replace_first(j, "\"keyframes\"", "\"frames\""), "missing field \"keyframes\""},
      {"wrong_node_name", replace_first(j, "\"robot1_head\"", "\"robot1_hat\""),
       "at nodes[11]: expected \"robot1_head\""},
      {"wrong_node_count", replace_first(j, "\"sky\", ", ""), "at nodes: expected 22 nodes, found 21"},
      {"short_frame", replace_first(j, "{\"t\": [", "{\"x\": 0}, {\"t\": ["),
       "keyframes[0].rbts: expected 22 RBTs, found 23"},
      {"missing_t", replace_first(j, "{\"t\": [", "{\"tt\": ["), "at keyframes[0].rbts[0]: missing field \"t\""},
      {"string_for_number", replace_first(j, "{\"t\": [", "{\"t\": [\"zero\", "),
       "keyframes[0].rbts[0].t: expected 3 numbers, found 4"},
      {"string_in_vector", replace_first(replace_first(j, "\"q\": [", "\"q\": [\"one\", "), ", ", ", "), ""},
      {"vector_wrong_length", replace_first(j, "\"q\": [", "\"q\": [1, "),
       "keyframes[0].rbts[0].q: expected 4 numbers, found 5"},
      {"infinity", replace_first(j, "{\"t\": [", "{\"t\": [1e999, "), ":5:12: not valid JSON: a malformed number"},
      {"nan_json", replace_first(j, "{\"t\": [", "{\"t\": [NaN, "), "not valid JSON"},
      {"steps_zero", replace_first(j, "\"keyframes\"", "\"steps_per_segment\": 0, \"keyframes\""),
       "steps_per_segment: 0 is outside"},
      {"bad_interpolation", replace_first(j, "\"keyframes\"", "\"interpolation\": \"cubic\", \"keyframes\""),
       "expected \"linear\" or \"catmull_rom\""},
      {"trailing_garbage_json", j + "garbage", "not valid JSON"},
      {"deeply_nested", "{\"a\": " + nested, ":1:22: JSON nested deeper than 16 levels"},
      {"classic_bad_header", "22\n", ":1: expected a header 'FRAMES RBTS_PER_FRAME'"},
      {"classic_negative_count", "-3 22\n", ":1: negative frame count -3"},
      {"classic_absurd_count", "99999999999 22\n", ":1: absurd frame count 99999999999"},
      {"classic_huge_count", "99999999999999999999999 22\n", ":1: absurd frame count"},
      {"classic_wrong_rbt_count", "1 21\n", ":1: expected 22 RBTs per frame, found 21"},
      {"classic_float_count", "1.5 22\n", ":1: expected an integer frame count"},
      {"classic_too_few_numbers", classic_with(1, rbt_line("0 0 0 1 0 0")), ":2: expected 7 numbers"},
      {"classic_too_many_numbers", classic_with(1, rbt_line("0 0 0 1 0 0 0 0")),
       ":2: expected 7 numbers 'tx ty tz qw qx qy qz' for sky, found 8"},
      {"classic_word", classic_with(1, rbt_line("0 0 zero 1 0 0 0")), ":2: number 3: expected a number, found 'zero'"},
      {"classic_nan", classic_with(1, rbt_line("0 nan 0 1 0 0 0")), ":2: number 2: not a finite number"},
      {"classic_inf", classic_with(1, rbt_line("0 0 0 inf 0 0 0")), ":2: number 4: not a finite number"},
      {"classic_zero_quat", classic_with(1, rbt_line("0 0 0 0 0 0 0")), ":2: a zero-length quaternion for sky"},
      {"classic_truncated", first_lines(valid_classic(), 10),
       ":11: the file ends early: frame 0 (of 2) has 9 of 22 RBTs"},
      {"classic_cut_mid_line", valid_classic().substr(0, 200), ":3: expected 7 numbers"},
      {"classic_trailing_garbage", valid_classic() + "1 2 3\n", ":46: unexpected content after the last frame"},
      {"json_zero_quat", replace_first(j, "\"q\": [", "\"q\": [0, 0, 0, 0], \"x\": ["),
       "rbts[0].q: a zero-length quaternion"},
  };
}

TEST_F(AnimationFileTest, EveryMalformedInputGetsOneLineNamingFileAndPosition) {
  for (const BadCase& c : bad_cases()) {
    SCOPED_TRACE(c.name);
    const std::string p = path(std::string(c.name) + ".anim");
    spit(p, c.text);
    try {
      read_animation_file(p, names());
      ADD_FAILURE() << c.name << ": no error";
    } catch (const AnimationFileError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(p, 0), 0u) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
      EXPECT_NE(msg.find(c.expect), std::string::npos) << msg;
    }
  }
}

// ---- files a user really has, and other programs ----

// A byte-order mark (as some Windows editors save UTF-8) is skipped, in both formats; CRLF line ends read as LF.
TEST_F(AnimationFileTest, AByteOrderMarkAndCrlfLineEndsReadAsWithout) {
  const Animation anim = random_animation(3, 21);
  for (const char* name : {"bom.json", "bom.txt"}) {
    write_animation_file(path(name), anim, names());
    const std::string plain = slurp(path(name));
    std::string crlf;
    for (char c : plain) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    for (const std::string& text : {"\xEF\xBB\xBF" + plain, crlf, "\xEF\xBB\xBF" + crlf}) {
      std::ofstream(path(name), std::ios::binary) << text;
      expect_same_bits(read_animation_file(path(name), names()), anim);
    }
  }
  // Only at the start: a mark elsewhere is content, and the error says where.
  std::ofstream(path("late.txt"), std::ios::binary) << "3 22\n\xEF\xBB\xBF";
  EXPECT_THROW(read_animation_file(path("late.txt"), names()), AnimationFileError);
}

// However long the offending input, a message quotes about 80 characters of it, marked as cut.
TEST_F(AnimationFileTest, MessagesQuoteAtMost80CharactersOfTheInput) {
  const std::string huge(10'000'000, 'z');
  auto interpolation_named = [](const std::string& name) {
    std::string nodes;
    for (const auto& n : names()) nodes += (nodes.empty() ? "\"" : ", \"") + n + "\"";
    return "{\"format\": \"keyframer-animation\", \"version\": 1, \"nodes\": [" + nodes + "], \"interpolation\": \"" +
           name + "\", \"keyframes\": []}";
  };
  auto message_for = [&](const std::string& name, const std::string& text) {
    std::ofstream(path(name), std::ios::binary) << text;
    try {
      read_animation_file(path(name), names());
    } catch (const AnimationFileError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  for (const std::string& m :
       {message_for("word.txt", "1 22\n0 0 " + huge + " 1 0 0 0\n"), message_for("count.txt", huge + " 22\n"),
        message_for("number.json", "{\"format\": 1" + std::string(10'000'000, '9') + "}"),
        message_for("string.json", interpolation_named(huge))}) {
    EXPECT_LT(m.size(), 300u) << m.substr(0, 300);
    EXPECT_NE(m.find("(cut, "), std::string::npos) << m.substr(0, 300);
    EXPECT_EQ(m.find('\n'), std::string::npos);
  }
  EXPECT_EQ(quote_input("short"), "'short'");
  EXPECT_EQ(quote_input(std::string(81, 'a')), "'" + std::string(80, 'a') + "...' (cut, 81 characters)");
}

// An input quoted in a message never breaks its line: line breaks, tabs and other control characters show as one
// space. (fuzz_json found a range whose dump held line breaks: tests/fuzz/regressions/json/range_with_newlines.)
TEST_F(AnimationFileTest, AQuotedInputWithLineBreaksStaysOnOneLine) {
  EXPECT_EQ(quote_input("a\nb\r\n\tc  d\x01"), "'a b c d '");
  EXPECT_EQ(cut_for_message("[1,\n   2]"), "[1, 2]");
  std::string m;
  try {
    parse_animation(
        "{\"format\": \"keyframer-animation\", \"version\": 1,\n \"range\": [\"a\",\n  {\"t\"\n  :1}],\n"
        " \"keyframes\": []}",
        "range.json", names());
  } catch (const AnimationFileError& e) {
    m = e.what();
  }
  EXPECT_EQ(m.rfind("range.json: at range: ", 0), 0u) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

// Another program truncates and rewrites a large file while it is read, again and again: every read either
// succeeds or gives one line, and the process lives (the reader reads, never maps, so there is no SIGBUS).
TEST_F(AnimationFileTest, AFileChangingWhileReadGivesALineOrAnAnimationNeverASignal) {
  Animation anim = random_animation(4000, 23);  // about 14 MB
  const std::string text = format_animation(anim, names(), AnimationFormat::json);
  const std::string file = path("moving.json");
  std::ofstream(file, std::ios::binary) << text;
  std::atomic<bool> stop{false};
  std::thread other([&] {
    for (int round = 0; !stop; ++round) {
      const int fd = ::open(file.c_str(), O_WRONLY);
      if (fd < 0) continue;
      if (::ftruncate(fd, static_cast<off_t>(round % 7) * 1'000'000) != 0) ADD_FAILURE() << "ftruncate";
      const auto n = ::pwrite(fd, text.data(), text.size(), 0);
      (void)n;
      ::close(fd);
    }
  });
  int read_ok = 0, refused = 0;
  for (int i = 0; i < 60; ++i) {
    try {
      const Animation got = read_animation_file(file, names());
      ++read_ok;
      EXPECT_LE(got.keyframes.size(), anim.keyframes.size());
    } catch (const AnimationFileError& e) {
      ++refused;
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  }
  stop = true;
  other.join();
  EXPECT_EQ(read_ok + refused, 60);
}

// ---- per-keyframe timing ----

TEST_F(AnimationFileTest, StepsAndEasesRoundTripAndOldFilesHaveNone) {
  Animation anim = random_animation(6, 41);
  anim.timing.resize(6);
  anim.timing[1] = {30, Ease::in};
  anim.timing[2] = {std::nullopt, Ease::hold};
  anim.timing[3] = {1000000, Ease::linear};
  anim.timing[4] = {1, Ease::in_out};
  anim.timing[5] = {std::nullopt, Ease::bezier, {0.42, -0.5, 0.58, 2}};  // the limits of y included
  write_animation_file(path("timed.json"), anim, names());
  const std::string text = slurp(path("timed.json"));
  EXPECT_NE(text.find("\"steps\": 30, \"ease\": \"in\"}"), std::string::npos);
  EXPECT_NE(text.find("\"ease\": [0.42, -0.5, 0.58, 2]}"), std::string::npos);
  const Animation back = read_animation_file(path("timed.json"), names());
  expect_same_bits(back, anim);
  EXPECT_TRUE(back.timed());
  // Written again, the same bytes.
  write_animation_file(path("again.json"), back, names());
  EXPECT_EQ(slurp(path("again.json")), text);
  // A file without the fields: no timing at all (it plays exactly as before).
  const Animation plain = random_animation(5, 42);
  write_animation_file(path("plain.json"), plain, names());
  EXPECT_TRUE(read_animation_file(path("plain.json"), names()).timing.empty());
  EXPECT_EQ(slurp(path("plain.json")).find("steps\""), std::string::npos);
}

TEST_F(AnimationFileTest, BadStepsOrEaseAreOneLineNamingTheKeyframe) {
  Animation anim = random_animation(3, 43);
  const std::string good = format_animation(anim, names(), AnimationFormat::json);
  struct Case {
    std::string field, expect;
  };
  const Case cases[] = {
      {", \"steps\": 0", "at keyframes[1].steps: 0 is outside 1..1000000"},
      {", \"steps\": -3", "at keyframes[1].steps: -3 is outside 1..1000000"},
      {", \"steps\": 2000000", "at keyframes[1].steps: 2000000 is outside 1..1000000"},
      {", \"steps\": 1.5", "at keyframes[1].steps: expected an integer, found a number"},
      {", \"steps\": \"ten\"", "at keyframes[1].steps: expected an integer, found a string"},
      {", \"ease\": \"bouncy\"",
       "at keyframes[1].ease: expected \"linear\", \"in\", \"out\", \"in_out\", \"hold\" or [x1, y1, x2, y2], found "
       "\"bouncy\""},
      {", \"ease\": 3",
       "at keyframes[1].ease: expected \"linear\", \"in\", \"out\", \"in_out\", \"hold\" or [x1, y1, x2, y2], found 3"},
      // Bezier eases: four numbers, x in [0, 1], y in [-1, 2].
      {", \"ease\": [0.5, 0, 1]", "at keyframes[1].ease: expected 4 numbers, found 3"},
      {", \"ease\": [0.5, 0, 1, 1, 0]", "at keyframes[1].ease: expected 4 numbers, found 5"},
      {", \"ease\": [0.5, \"up\", 1, 1]", "at keyframes[1].ease[1]: expected a number, found a string"},
      {", \"ease\": [1.5, 0, 0.5, 1]", "at keyframes[1].ease: x1 = 1.5 is outside [0, 1]"},
      {", \"ease\": [0.5, 0, -0.25, 1]", "at keyframes[1].ease: x2 = -0.25 is outside [0, 1]"},
      {", \"ease\": [0.5, -1.5, 0.5, 1]", "at keyframes[1].ease: y1 = -1.5 is outside [-1, 2]"},
      {", \"ease\": [0.5, 0, 0.5, 3]", "at keyframes[1].ease: y2 = 3 is outside [-1, 2]"},
  };
  for (const Case& c : cases) {
    // After the second keyframe's RBT list.
    std::size_t at = good.find("{\"rbts\"");
    at = good.find("{\"rbts\"", at + 1);
    at = good.find("]}]}", at);  // the last RBT's q, the RBT, the list, the keyframe
    std::string text = good;
    text.insert(at + 3, c.field);
    EXPECT_EQ(refusal(text), path("bad.json") + ": " + c.expect) << c.field;
  }
}

// ---- playback mode and range ----

TEST_F(AnimationFileTest, ModeAndRangeRoundTripAndOldFilesPlayOnceOverEverything) {
  Animation anim = random_animation(7, 44);  // shown keyframes 0 .. 4
  anim.playback_mode = PlaybackMode::ping_pong;
  anim.range = KeyRange{1, 3};
  write_animation_file(path("ranged.json"), anim, names());
  const std::string text = slurp(path("ranged.json"));
  EXPECT_NE(text.find("\"playback_mode\": \"ping_pong\""), std::string::npos);
  EXPECT_NE(text.find("\"range\": [1, 3]"), std::string::npos);
  const Animation back = read_animation_file(path("ranged.json"), names());
  EXPECT_EQ(back.playback_mode, PlaybackMode::ping_pong);
  ASSERT_TRUE(back.range);
  EXPECT_EQ(*back.range, (KeyRange{1, 3}));
  const Animation plain = random_animation(5, 45);
  write_animation_file(path("plain.json"), plain, names());
  const Animation old = read_animation_file(path("plain.json"), names());
  EXPECT_EQ(old.playback_mode, PlaybackMode::once);
  EXPECT_FALSE(old.range);
  EXPECT_EQ(slurp(path("plain.json")).find("range"), std::string::npos);
}

TEST_F(AnimationFileTest, BadModeOrRangeIsOneLineNamingTheField) {
  const std::string good = format_animation(random_animation(6, 46), names(), AnimationFormat::json);  // 0 .. 3
  struct Case {
    std::string field, expect;
  };
  const Case cases[] = {
      {"\"playback_mode\": \"bounce\", ",
       "at playback_mode: expected \"once\", \"loop\" or \"ping_pong\", found \"bounce\""},
      {"\"playback_mode\": 2, ", "at playback_mode: expected \"once\", \"loop\" or \"ping_pong\", found 2"},
      {"\"range\": [2, 1], ", "at range: [2, 1] is not a range of shown keyframes, first before last (0 .. 3)"},
      {"\"range\": [0, 4], ", "at range: [0, 4] is not a range of shown keyframes, first before last (0 .. 3)"},
      {"\"range\": [-1, 2], ", "at range: [-1, 2] is not a range of shown keyframes, first before last (0 .. 3)"},
      {"\"range\": [1], ", "at range: expected [first, last], two keyframe numbers, found [1]"},
      {"\"range\": [0.5, 2], ",
       "at range: expected [first, last], two keyframe numbers, found [0.5, 2]"},  // as written
  };
  for (const Case& c : cases) {
    std::string text = good;
    text.insert(text.find("\"keyframes\""), c.field);
    EXPECT_EQ(refusal(text), path("bad.json") + ": " + c.expect) << c.field;
  }
}

// Keys of one node at a time: a `null` entry is no key of that node in that keyframe. A file with nulls reads back
// bit for bit (nulls where they were), a keyframe of nulls only is one line naming it, and the classic format,
// which holds whole keyframes, gets each node's value in each keyframe and a line saying so.
TEST_F(AnimationFileTest, NullEntriesAreKeysLeftOutAndRoundTrip) {
  Animation anim = random_animation(5, 71);
  anim.keyframes[1].set(3, kNoKey);
  anim.keyframes[2].set(0, kNoKey);
  anim.keyframes[2].set(21, kNoKey);
  EXPECT_EQ(write_animation_file(path("gaps.json"), anim, names()), "");
  const std::string text = slurp(path("gaps.json"));
  EXPECT_NE(text.find("\n    null,"), std::string::npos) << text.substr(0, 400);
  const Animation back = read_animation_file(path("gaps.json"), names());
  expect_same_bits(anim, back);
  EXPECT_FALSE(is_key(back.keyframes[1][3]));
  EXPECT_TRUE(is_key(back.keyframes[1][4]));
  EXPECT_EQ(key_count(back.keyframes[2]), kRbtNodeCount - 2);
  // Without nulls, the text is what it always was: no "null" anywhere.
  EXPECT_EQ(format_animation(random_animation(5, 71), names(), AnimationFormat::json).find("null"), std::string::npos);
}

TEST_F(AnimationFileTest, AKeyframeOfNullsOnlyIsRefusedNamingIt) {
  Animation anim = random_animation(3, 72);
  const Animation dense = anim;
  anim.keyframes[1] = Frame(kRbtNodeCount, kNoKey);  // written as nulls only
  const std::string text = format_animation(anim, names(), AnimationFormat::json);
  spit(path("nulls.json"), text);
  try {
    (void)read_animation_file(path("nulls.json"), names());
    ADD_FAILURE() << "a keyframe without keys was read";
  } catch (const AnimationFileError& e) {
    EXPECT_NE(std::string(e.what()).find("keyframes[1].rbts: every entry is null: a keyframe holds a key"),
              std::string::npos)
        << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
  // "nul" or "nulls" are no null.
  spit(path("nul.json"),
       replace_first_for_test(format_animation(dense, names(), AnimationFormat::json), "{\"t\"", "nul, {\"t\""));
  EXPECT_THROW((void)read_animation_file(path("nul.json"), names()), AnimationFileError);
}

TEST_F(AnimationFileTest, TheClassicFormatWritesEachNodesValueWhereAKeyIsLeftOut) {
  Animation anim = random_animation(5, 73);
  anim.steps_per_segment = 10;
  const RigTForm k1 = anim.keyframes[1][2], k3 = anim.keyframes[3][2];
  anim.keyframes[2].set(2, kNoKey);  // between keyframes 1 and 3 (shown 0 and 2): halfway, linearly
  const std::string note = write_animation_file(path("gaps.txt"), anim, names());
  EXPECT_EQ(note, path("gaps.txt") +
                      ": the classic format holds whole keyframes: each node's value is written in every keyframe");
  const Animation back = read_animation_file(path("gaps.txt"), names());
  ASSERT_EQ(back.keyframes.size(), 5u);
  const RigTForm mid = back.keyframes[2][2];
  EXPECT_TRUE(is_key(mid));
  EXPECT_LT(test::max_abs(mid.t, (k1.t + k3.t) * 0.5), 1e-9);
  EXPECT_EQ(back.keyframes[1][2], k1);
  EXPECT_EQ(back.keyframes[2][3], anim.keyframes[2][3]);
}

}  // namespace
}  // namespace kf

namespace kf {
namespace {

// A big file leaves nothing behind once read: the reader's text buffer and simdjson's parser (about six times the
// text) are freed past kJsonKeepBytes, so what stays is the keyframes. A small file keeps them for the next read.
TEST_F(AnimationFileTest, ReadingABigFileKeepsNoParserMemory) {
  const Animation small = random_animation(4, 91);
  write_animation_file(path("small.json"), small, names());
  (void)read_animation_file(path("small.json"), names());
  EXPECT_GT(json_text_buffer().capacity(), 0u);  // kept
  const Animation big = random_animation(5000, 92);
  write_animation_file(path("big.json"), big, names());
  ASSERT_GT(std::filesystem::file_size(path("big.json")), kJsonKeepBytes);
  const Animation back = read_animation_file(path("big.json"), names());
  expect_same_bits(big, back);
  EXPECT_EQ(json_text_buffer().capacity(), 0u);
}

}  // namespace
}  // namespace kf
