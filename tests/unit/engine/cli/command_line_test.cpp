// The command-line plumbing every program shares: sizes, mode and view names, exit statuses of exceptions.
#include <gtest/gtest.h>

#include <new>
#include <stdexcept>

#include "editor/display_names.h"
#include "engine/cli/command_line.h"
#include "engine/cli/exit_status.h"
#include "engine/render/vk_check.h"
#include "engine/runtime/animation_snapshot.h"
#include "engine/scene/robot_scene.h"

namespace kf {
namespace {

TEST(CommandLine, ImageSizesAreWxHWithinTheLimit) {
  const auto s = parse_image_size("640x360");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->width, 640);
  EXPECT_EQ(s->height, 360);
  EXPECT_TRUE(parse_image_size("1x8192"));
  for (const char* bad : {"0x10", "10x0", "8193x10", "100000x100000", "big", "10x", "x10", "+5x5", "5x5x5", "-5x5",
                          " 5x5", "5 x5", "", "x"}) {
    EXPECT_FALSE(parse_image_size(bad)) << bad;
  }
}

// The one number reader of the tools' options (--min-match, --tolerance, --tolerance-deg, ...): a finite decimal,
// all of the word, in its range, closed or open; and through ArgCursor the line that names option, value and range.
TEST(CommandLine, NumbersAreFiniteDecimalsWithinTheirRange) {
  EXPECT_EQ(parse_number("0.5", {0.0, 1.0}), 0.5);
  EXPECT_EQ(parse_number("1e-6", {0.0, 1.0, true}), 1e-6);
  EXPECT_EQ(parse_number("100", {0.0, 100.0}), 100.0);
  EXPECT_EQ(parse_number("0", {0.0, 100.0}), 0.0);
  EXPECT_FALSE(parse_number("0", {0.0, 1.0, true}));
  EXPECT_FALSE(parse_number("1", {0.0, 1.0, true}));
  for (const char* bad : {"", "x", "0.5x", " 0.5", "0.5 ", "inf", "nan", "1e999", "-0.1", "100.5", "0,5"}) {
    EXPECT_FALSE(parse_number(bad, {0.0, 100.0})) << bad;
  }
  std::string words[] = {"prog", "--tolerance", "2"};
  char* argv[] = {words[0].data(), words[1].data(), words[2].data()};
  ArgCursor args(3, argv);
  ASSERT_TRUE(args.next());
  try {
    (void)args.number({0.0, 1.0, true}, "a number above 0 and below 1");
    ADD_FAILURE() << "2 was taken as a number below 1";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "--tolerance 2: expected a number above 0 and below 1");
  }
}

TEST(CommandLine, ModeAndViewNamesRoundTrip) {
  for (Interpolation m : {Interpolation::linear, Interpolation::catmull_rom}) {
    EXPECT_EQ(interpolation_from_name(interpolation_file_name(m)), m);
  }
  EXPECT_FALSE(interpolation_from_name("Catmull-Rom"));
  EXPECT_STREQ(interpolation_display_name(Interpolation::catmull_rom), "Catmull-Rom");
  const Scene scene = make_robot_scene();
  ASSERT_EQ(scene.eyes.size(), 3u);
  for (View v = 0; v < scene.eyes.size(); ++v) {
    EXPECT_EQ(view_from_name(scene, view_name(scene, v)), v);
    EXPECT_EQ(eye_node(scene, v), scene.eyes[v]);
  }
  EXPECT_EQ(view_name(scene, 0), "sky");
  EXPECT_EQ(view_name(scene, 1), "robot1");
  EXPECT_EQ(view_name(scene, 2), "robot2");
  EXPECT_FALSE(view_from_name(scene, "top"));
}

TEST(CommandLine, AnEscapingExceptionGetsTheStatusOfItsKind) {
  const Program p{"p", "usage: p [--x]"};
  testing::internal::CaptureStderr();
  EXPECT_EQ(run_main(p, [] { return 7; }), 7);
  EXPECT_EQ(run_main(p, []() -> int { throw NoVulkanDevice("no device"); }), kExitNoVulkan);
  EXPECT_EQ(run_main(p, []() -> int { throw VulkanError("lost", VK_ERROR_DEVICE_LOST); }), kExitNoVulkan);
  EXPECT_EQ(run_main(p, []() -> int { throw std::runtime_error("disk full"); }), kExitFailure);
  EXPECT_EQ(run_main(p, []() -> int { throw std::bad_alloc(); }), kExitFailure);
  EXPECT_EQ(run_main(p, []() -> int { usage_error("--x needs a value"); }), kExitUsage);
  const std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_NE(printed.find("p: disk full\n"), std::string::npos) << printed;
  EXPECT_NE(printed.find("p: out of memory\n"), std::string::npos) << printed;
  EXPECT_NE(printed.find("p: the Vulkan device was lost"), std::string::npos) << printed;
  EXPECT_NE(printed.find("p: --x needs a value\nusage: p [--x]\n"), std::string::npos) << printed;
  // The session's ending uses the same mapping: a Vulkan failure 3, anything else 6.
  EXPECT_EQ(ending_for(VulkanError("oom", VK_ERROR_OUT_OF_DEVICE_MEMORY)).status, kExitNoVulkan);
  EXPECT_EQ(ending_for(std::runtime_error("x")).status, kExitFailure);
  // Script errors keep 1, a wrong command line 2: no exception is either of them.
  EXPECT_NE(kExitFailure, kExitScript);
  EXPECT_NE(kExitFailure, kExitUsage);
}

TEST(CommandLine, HelpPrintsTheUsageAndSucceeds) {
  const Program p{"p", "usage: p [--x]"};
  char prog[] = "p", help[] = "--help";
  char* argv[] = {prog, help};
  testing::internal::CaptureStdout();
  EXPECT_EQ(run_main(p,
                     [&] {
                       ArgCursor args(2, argv);
                       while (args.next()) args.unknown_option();
                       return 9;
                     }),
            kExitOk);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "usage: p [--x]\n");
}

TEST(CommandLine, OneDeviceParserForEveryProgram) {
  EXPECT_EQ(parse_device_choice("auto")->kind, DeviceChoice::Kind::automatic);
  EXPECT_EQ(parse_device_choice("lavapipe")->kind, DeviceChoice::Kind::cpu);
  const auto two = parse_device_choice("2");
  ASSERT_TRUE(two);
  EXPECT_EQ(two->kind, DeviceChoice::Kind::index);
  EXPECT_EQ(two->index, 2u);
  EXPECT_EQ(two->name(), "2");
  for (const char* bad : {"gpu", "", "-1", "1x", " 1", "Auto"}) EXPECT_FALSE(parse_device_choice(bad)) << bad;
}

// Plain words fill the program's slots in order; one more is refused naming it, and an unknown option is refused
// before it could take a slot.
TEST(CommandLine, PlainWordsFillTheSlotsInOrderAndOneMoreIsRefused) {
  std::string words[] = {"prog", "a.json", "b.json", "c.json", "--nope"};
  char* argv[] = {words[0].data(), words[1].data(), words[2].data(), words[3].data(), words[4].data()};
  ArgCursor args(5, argv);
  std::string first, second;
  ASSERT_TRUE(args.next());
  args.positional({&first, &second}, "two animations");
  ASSERT_TRUE(args.next());
  args.positional({&first, &second}, "two animations");
  EXPECT_EQ(first, "a.json");
  EXPECT_EQ(second, "b.json");
  ASSERT_TRUE(args.next());
  try {
    args.positional({&first, &second}, "two animations");
    ADD_FAILURE() << "a third word was taken";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "more than two animations: c.json");
  }
  ASSERT_TRUE(args.next());
  std::string empty;
  try {
    args.positional({&empty}, "one file");
    ADD_FAILURE() << "an unknown option was taken as a word";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "unknown option --nope");
  }
  EXPECT_TRUE(empty.empty());
}

}  // namespace
}  // namespace kf
