#pragma once
// Comparing folders of PNGs pairwise with the golden tolerance, and the HTML report of the comparison: a summary
// table, and per pair the expected, actual and difference images side by side with a button that flips between
// expected and actual. The report is one self-contained file (images inlined as data: URIs, no network).
#include <optional>
#include <string>
#include <vector>

#include "engine/image/compare.h"

namespace kf {

struct PairResult {
  std::string name;  // the file name, the same in both folders
  std::string expected_path, actual_path;
  bool pass = false;
  std::string problem;         // empty, or why the pair fails without a pixel comparison (missing, unreadable, sizes)
  int max_channel_diff = 0;    // out of 255
  std::size_t off_pixels = 0;  // beyond the tolerance
  std::size_t total_pixels = 0;
  double off_fraction() const {
    return total_pixels ? static_cast<double>(off_pixels) / static_cast<double>(total_pixels) : 0.0;
  }
  const char* verdict() const { return pass ? "pass" : problem.empty() ? "fail" : "error"; }
};

// One pair: reads both files (a missing or unreadable one is an error, as are different sizes).
PairResult compare_pair(const std::string& name, const std::string& expected_path, const std::string& actual_path,
                        const GoldenTolerance& tolerance);
// Every *.png in either folder, by name: the pairs that fail first, then those that pass, each in name order.
std::vector<PairResult> compare_folders(const std::string& expected_dir, const std::string& actual_dir,
                                        const GoldenTolerance& tolerance);

// The table for a CI log: one line per pair (verdict, worst channel difference, share of pixels off, name) and a
// summary line.
std::string summary_table(const std::vector<PairResult>& results, const GoldenTolerance& tolerance);

// Writes DIR/index.html (DIR is made when missing) and returns its path. Reads the images again, one pair at a
// time, so memory stays at one pair however many there are. Throws std::runtime_error naming the file on failure.
std::string write_report(const std::string& dir, const std::vector<PairResult>& results,
                         const GoldenTolerance& tolerance, const std::string& title);

// A golden check: nothing when `actual` matches `golden`; otherwise one line saying how they differ and where the
// report (written into `report_dir`) is, for a test to print.
std::optional<std::string> check_golden(const std::string& golden, const std::string& actual,
                                        const std::string& report_dir, const GoldenTolerance& tolerance = {});

}  // namespace kf
