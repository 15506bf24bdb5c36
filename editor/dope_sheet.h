#pragma once
// The dope sheet ('r', docs/manual.md "The dope sheet"): a row per node, a diamond per key on a time axis, and the
// map between its rows and axis and window pixels (origin top left, y down). The HUD draws with it and the editor
// grabs keys with it, so a press lands where the diamond is drawn.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

namespace kf {

class DopeSheetLayout {
 public:
  static constexpr double kTop = 10, kRowHeight = 12;        // row i spans y from kTop + 12 i to kTop + 12 (i + 1)
  static constexpr double kNameLeft = 10, kNameRight = 110;  // a row's name, cut to fit before kNameRight
  static constexpr double kAxisLeft = 120, kAxisRightMargin = 10;
  static constexpr double kDiamond = 4;  // from a diamond's centre to its corners
  static constexpr double kGrab = 6;     // a press this near a diamond's centre, in both x and y, grabs it

  // `bottom`: the y the rows must end above (the HUD's lower panel's top, or the window's height); `last_step`:
  // C_{n-1} (C_0 is 0); `rows`: the frame's node count; `scroll`: the first row shown.
  DopeSheetLayout(int width, int bottom, std::size_t rows, std::size_t scroll, std::int64_t last_step)
      : x1_(width - kAxisRightMargin),
        bottom_(bottom),
        rows_(rows),
        scroll_(std::min(scroll, rows)),
        last_step_(last_step) {}

  double x0() const { return kAxisLeft; }
  double x1() const { return x1_; }
  std::size_t scroll() const { return scroll_; }
  // How many rows are shown: those from the scroll row on that end above `bottom`.
  std::size_t visible_rows() const {
    const double fit = std::floor((bottom_ - kTop) / kRowHeight);
    return std::min(rows_ - scroll_, fit > 0 ? static_cast<std::size_t>(fit) : std::size_t{0});
  }
  // The top and the middle of node `row`'s row (it must be shown).
  double row_top(std::size_t row) const { return kTop + kRowHeight * static_cast<double>(row - scroll_); }
  double row_middle(std::size_t row) const { return row_top(row) + kRowHeight / 2; }
  // The shown row at y, if any.
  std::optional<std::size_t> row_at(double y) const {
    if (y < kTop) return std::nullopt;
    const auto i = static_cast<std::size_t>((y - kTop) / kRowHeight);
    if (i >= visible_rows()) return std::nullopt;
    return scroll_ + i;
  }
  // A key at step C's centre x; the step a drag at x shows (rounded, clamped to [0, C_{n-1}]).
  double x_of_step(std::int64_t step) const {
    return last_step_ > 0 ? x0() + (x1_ - x0()) * static_cast<double>(step) / static_cast<double>(last_step_) : x0();
  }
  std::int64_t step_at(double x) const {
    if (x1_ <= x0()) return 0;
    const double k = std::round((x - x0()) * static_cast<double>(last_step_) / (x1_ - x0()));
    return static_cast<std::int64_t>(std::clamp(k, 0.0, static_cast<double>(last_step_)));
  }

 private:
  double x1_;
  double bottom_;
  std::size_t rows_;
  std::size_t scroll_;
  std::int64_t last_step_;
};

// A row's keys as the HUD draws them: each key's diamond, except that keys of one colour whose centres follow each
// other within kRunGap pixels make one run, drawn as their diamonds' union (a diamond stretched from the first
// centre to the last: at a gap of half a pixel or less the notches between diamonds are at most a quarter pixel
// deep, so it looks the same). A list of 10,000 keyframes then draws a few hundred shapes a row, not 10,000; keys a
// pixel or more apart, as in any list a person keys by hand, are drawn one diamond each, as they always were.
struct DiamondRun {
  double first = 0, last = 0;  // the first and the last centre's x (the same for a single diamond)
  bool current = false;        // the current keyframe's key (yellow), always a run of its own
};
class DiamondRuns {
 public:
  static constexpr double kRunGap = 0.5;
  explicit DiamondRuns(std::vector<DiamondRun>& out) : out_(out) { out_.clear(); }
  // The row's keys in keyframe order (their x never decreases).
  void add(double x, bool current) {
    if (!current && !out_.empty() && !out_.back().current && !ended_ && x - out_.back().last <= kRunGap) {
      out_.back().last = x;
      return;
    }
    out_.push_back({x, x, current});
    ended_ = false;
  }
  // The run open now takes no more keys (a key of this row drawn elsewhere, as the one being dragged, comes between).
  void end_run() { ended_ = true; }

 private:
  std::vector<DiamondRun>& out_;
  bool ended_ = false;
};

}  // namespace kf
