#include "tools/compare/compare_report.h"

#include <openssl/evp.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "engine/io/file_io.h"

namespace kf {

namespace fs = std::filesystem;

PairResult compare_pair(const std::string& name, const std::string& expected_path, const std::string& actual_path,
                        const GoldenTolerance& tolerance) {
  PairResult r;
  r.name = name;
  r.expected_path = expected_path;
  r.actual_path = actual_path;
  if (!fs::exists(expected_path)) {
    r.problem = "missing in the expected folder";
    return r;
  }
  if (!fs::exists(actual_path)) {
    r.problem = "missing in the actual folder";
    return r;
  }
  RgbaImage expected, actual;
  try {
    expected = read_png(expected_path);
    actual = read_png(actual_path);
  } catch (const std::runtime_error& e) {
    r.problem = e.what();
    return r;
  }
  const ImageDiff d = compare_images(expected, actual, tolerance);
  if (!d.same_size) {
    r.problem = "sizes differ: " + std::to_string(expected.width) + "x" + std::to_string(expected.height) +
                " expected, " + std::to_string(actual.width) + "x" + std::to_string(actual.height) + " actual";
    return r;
  }
  r.max_channel_diff = d.max_channel_diff;
  r.off_pixels = d.mismatched_pixels;
  r.total_pixels = d.total_pixels;
  r.pass = d.within(tolerance);
  return r;
}

std::vector<PairResult> compare_folders(const std::string& expected_dir, const std::string& actual_dir,
                                        const GoldenTolerance& tolerance) {
  std::set<std::string> names;
  for (const std::string& dir : {expected_dir, actual_dir}) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      if (e.path().extension() == ".png") names.insert(e.path().filename().string());
    }
    if (ec) throw std::runtime_error(dir + ": cannot list the folder: " + ec.message());
  }
  std::vector<PairResult> results;
  for (const std::string& name : names) {
    results.push_back(compare_pair(name, (fs::path(expected_dir) / name).string(),
                                   (fs::path(actual_dir) / name).string(), tolerance));
  }
  std::stable_partition(results.begin(), results.end(), [](const PairResult& r) { return !r.pass; });
  return results;
}

namespace {

std::string percent(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f%%", 100.0 * fraction);
  return buf;
}

std::string tolerance_text(const GoldenTolerance& t) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%d/255 on at least %.3g%% of the pixels", t.max_channel_diff,
                100.0 * t.min_matching_fraction);
  return buf;
}

std::string html_escaped(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string base64(const std::string& bytes) {
  std::string out(4 * ((bytes.size() + 2) / 3) + 1, '\0');
  const int n = EVP_EncodeBlock(reinterpret_cast<unsigned char*>(out.data()),
                                reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<int>(bytes.size()));
  out.resize(static_cast<std::size_t>(n));
  return out;
}

std::string png_data_uri(const std::string& path) { return "data:image/png;base64," + base64(read_file(path)); }

// The difference image as a PNG data: URI, through a temporary file beside the report.
std::string diff_data_uri(const PairResult& r, const GoldenTolerance& tolerance, const fs::path& scratch) {
  const ImageDiff d = compare_images(read_png(r.expected_path), read_png(r.actual_path), tolerance);
  write_png(scratch.string(), d.diff);
  std::string uri = png_data_uri(scratch.string());
  fs::remove(scratch);
  return uri;
}

constexpr const char* kStyle = R"(<style>
body { font-family: sans-serif; margin: 1.5em; background: #f4f4f4; color: #222; }
table.summary { border-collapse: collapse; margin-bottom: 1.5em; }
table.summary td, table.summary th { padding: 0.25em 0.8em; border-bottom: 1px solid #ccc; text-align: left; }
td.num { text-align: right; font-family: monospace; }
.verdict-pass { color: #176b17; font-weight: bold; }
.verdict-fail, .verdict-error { color: #b00020; font-weight: bold; }
section.pair { background: white; padding: 0.8em; margin-bottom: 1.2em; border-left: 6px solid #176b17; }
section.pair[data-verdict="fail"], section.pair[data-verdict="error"] { border-left-color: #b00020; }
.images { display: flex; gap: 1em; flex-wrap: wrap; }
h1 { font-size: 1.3em; word-break: break-all; }
figure { margin: 0; max-width: 258px; }
figure img { max-width: 256px; image-rendering: pixelated; border: 1px solid #999; }
figcaption { font-size: 0.85em; color: #555; word-break: break-all; }
button.flip { margin-top: 0.3em; }
</style>
)";

constexpr const char* kScript = R"(<script>
// Flip: the third picture shows the expected image or the actual one; the button (or a click on it) swaps them.
function flip(id) {
  const img = document.getElementById(id);
  const showing = img.dataset.showing === 'expected' ? 'actual' : 'expected';
  img.src = document.getElementById(id + '-' + showing).src;
  img.dataset.showing = showing;
  document.getElementById(id + '-label').textContent = 'flip: showing ' + showing;
}
</script>
)";

}  // namespace

std::string summary_table(const std::vector<PairResult>& results, const GoldenTolerance& tolerance) {
  std::ostringstream out;
  std::size_t passed = 0;
  out << "verdict  worst  pixels off  name\n";
  for (const PairResult& r : results) {
    passed += r.pass ? std::size_t{1} : std::size_t{0};
    char line[64];
    if (r.problem.empty()) {
      std::snprintf(line, sizeof line, "%-7s %3d/255 %11s  ", r.verdict(), r.max_channel_diff,
                    percent(r.off_fraction()).c_str());
      out << line << r.name << "\n";
    } else {
      std::snprintf(line, sizeof line, "%-7s %7s %11s  ", r.verdict(), "-", "-");
      out << line << r.name << " (" << r.problem << ")\n";
    }
  }
  out << passed << " of " << results.size() << " images match (tolerance " << tolerance_text(tolerance) << ")\n";
  return out.str();
}

std::string write_report(const std::string& dir, const std::vector<PairResult>& results,
                         const GoldenTolerance& tolerance, const std::string& title) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create the report folder: " + ec.message());
  const fs::path index = fs::path(dir) / "index.html";
  // Streamed into a temporary file beside it and renamed, so a reader never sees half a report.
  const fs::path partial = fs::path(dir) / ".index.html.partial";
  std::ofstream html(partial, std::ios::binary | std::ios::trunc);
  if (!html) throw std::runtime_error(partial.string() + ": cannot write the report");
  std::size_t passed = 0;
  for (const PairResult& r : results) passed += r.pass ? std::size_t{1} : std::size_t{0};
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << html_escaped(title)
       << "</title>\n"
       << kStyle << kScript << "</head>\n<body>\n<h1>" << html_escaped(title) << "</h1>\n"
       << "<p id=\"summary\" data-passed=\"" << passed << "\" data-total=\"" << results.size() << "\">" << passed
       << " of " << results.size() << " images match (tolerance " << html_escaped(tolerance_text(tolerance))
       << ").</p>\n<table class=\"summary\">\n<tr><th>verdict</th><th>image</th><th>worst channel</th>"
       << "<th>pixels off</th><th>note</th></tr>\n";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const PairResult& r = results[i];
    html << "<tr class=\"pair-row\" data-name=\"" << html_escaped(r.name) << "\" data-verdict=\"" << r.verdict()
         << "\"><td class=\"verdict-" << r.verdict() << "\">" << r.verdict() << "</td><td><a href=\"#pair-" << i
         << "\">" << html_escaped(r.name) << "</a></td><td class=\"num\">"
         << (r.problem.empty() ? std::to_string(r.max_channel_diff) + "/255" : "-") << "</td><td class=\"num\">"
         << (r.problem.empty() ? percent(r.off_fraction()) : "-") << "</td><td>" << html_escaped(r.problem)
         << "</td></tr>\n";
  }
  html << "</table>\n";
  const fs::path scratch = fs::path(dir) / ".diff.tmp.png";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const PairResult& r = results[i];
    const std::string id = "flip-" + std::to_string(i);
    html << "<section class=\"pair\" id=\"pair-" << i << "\" data-name=\"" << html_escaped(r.name)
         << "\" data-verdict=\"" << r.verdict() << "\">\n<h2>" << html_escaped(r.name) << ": <span class=\"verdict-"
         << r.verdict() << "\">" << r.verdict() << "</span></h2>\n";
    if (!r.problem.empty()) {
      html << "<p>" << html_escaped(r.problem) << "</p>\n";
    } else {
      html << "<p>worst channel difference " << r.max_channel_diff << "/255; " << r.off_pixels << " of "
           << r.total_pixels << " pixels (" << percent(r.off_fraction()) << ") beyond " << tolerance.max_channel_diff
           << "/255</p>\n<div class=\"images\">\n";
      const std::string expected = png_data_uri(r.expected_path), actual = png_data_uri(r.actual_path);
      html << "<figure><img id=\"" << id << "-expected\" alt=\"expected\" src=\"" << expected
           << "\"><figcaption>expected: " << html_escaped(r.expected_path) << "</figcaption></figure>\n"
           << "<figure><img id=\"" << id << "-actual\" alt=\"actual\" src=\"" << actual
           << "\"><figcaption>actual: " << html_escaped(r.actual_path) << "</figcaption></figure>\n"
           << "<figure><img alt=\"difference\" class=\"diff\" src=\"" << diff_data_uri(r, tolerance, scratch)
           << "\"><figcaption>difference: off pixels in red over the expected image, dimmed</figcaption></figure>\n"
           << "<figure><img id=\"" << id << "\" class=\"flip\" alt=\"flip\" data-showing=\"expected\" src=\""
           << expected << "\" onclick=\"flip('" << id << "')\"><figcaption><button class=\"flip\" onclick=\"flip('"
           << id << "')\">flip</button> <span id=\"" << id
           << "-label\">flip: showing expected</span></figcaption></figure>\n"
           << "</div>\n";
    }
    html << "</section>\n";
  }
  html << "</body>\n</html>\n";
  html.close();
  if (!html) {
    fs::remove(partial, ec);
    throw std::runtime_error(index.string() + ": writing the report failed (disk full?)");
  }
  fs::rename(partial, index, ec);
  if (ec) throw std::runtime_error(index.string() + ": " + ec.message());
  return index.string();
}

}  // namespace kf

namespace kf {

std::optional<std::string> check_golden(const std::string& golden, const std::string& actual,
                                        const std::string& report_dir, const GoldenTolerance& tolerance) {
  const PairResult r = compare_pair(fs::path(golden).filename().string(), golden, actual, tolerance);
  if (r.pass) return std::nullopt;
  const std::string what = r.problem.empty()
                               ? std::to_string(r.off_pixels) + " of " + std::to_string(r.total_pixels) +
                                     " pixels differ by more than " + std::to_string(tolerance.max_channel_diff) +
                                     "/255 (worst " + std::to_string(r.max_channel_diff) + "/255)"
                               : r.problem;
  std::string report;
  try {
    report = "; report: " + write_report(report_dir, {r}, tolerance, "golden " + r.name);
  } catch (const std::runtime_error& e) {
    report = std::string("; no report: ") + e.what();
  }
  return r.name + ": " + what + "; actual " + actual + report;
}

}  // namespace kf
