// keyframer-compare EXPECTED_DIR ACTUAL_DIR [--report DIR] [--tolerance N/255] [--min-match PERCENT]
// Compares the PNGs of two folders pairwise (by name) with the golden tolerance; prints a table; exit 0 when every
// pair matches, 1 when one does not (or a folder holds no PNG), 2 for a wrong command line or a folder that
// cannot be read. --report writes DIR/index.html.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "engine/cli/command_line.h"
#include "engine/cli/exit_status.h"
#include "tools/compare/compare_report.h"

namespace {

using namespace kf;

constexpr Program kProgram{
    "keyframer-compare",
    "usage: keyframer-compare EXPECTED_DIR ACTUAL_DIR [--report DIR] [--tolerance N/255] [--min-match PERCENT]"};

struct Args {
  std::string expected, actual, report;
  GoldenTolerance tolerance;
};

Args parse(int argc, char** argv) {
  Args a;
  ArgCursor args(argc, argv);
  while (args.next()) {
    const std::string& arg = args.arg();
    const auto value = [&] { return args.value(); };
    if (arg == "--report") {
      a.report = value();
    } else if (arg == "--tolerance") {
      std::string v = value();
      const std::string whole = v;
      if (v.size() > 4 && v.compare(v.size() - 4, 4, "/255") == 0) v.resize(v.size() - 4);
      const auto n = parse_whole_number(v, 0, 255);
      if (!n) usage_error("--tolerance " + whole + ": expected N/255 with N from 0 to 255");
      a.tolerance.max_channel_diff = static_cast<int>(*n);
    } else if (arg == "--min-match") {
      a.tolerance.min_matching_fraction = args.number({0.0, 100.0}, "a percentage from 0 to 100") / 100.0;
    } else {
      args.positional({&a.expected, &a.actual}, "two folders");
    }
  }
  if (a.actual.empty()) usage_error("needs two folders, EXPECTED_DIR and ACTUAL_DIR");
  return a;
}

int run(const Args& args) {
  std::vector<PairResult> results;
  try {
    results = compare_folders(args.expected, args.actual, args.tolerance);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "keyframer-compare: %s\n", e.what());
    return kExitUsage;
  }
  if (results.empty()) {
    std::fprintf(stderr, "keyframer-compare: no PNG files in %s or %s\n", args.expected.c_str(), args.actual.c_str());
    return kExitScript;
  }
  std::fputs(summary_table(results, args.tolerance).c_str(), stdout);
  if (!args.report.empty()) {
    const std::string path =
        write_report(args.report, results, args.tolerance, "keyframer-compare: " + args.expected + " / " + args.actual);
    std::printf("report: %s\n", path.c_str());
  }
  for (const PairResult& r : results) {
    if (!r.pass) return kExitScript;
  }
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return kf::run_main(kProgram, [&] { return run(parse(argc, argv)); });
}
