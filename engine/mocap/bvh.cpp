#include "engine/mocap/bvh.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>

namespace kf {

namespace {

// The six channel names, in the order of their index.
constexpr std::array<std::string_view, 6> kChannelNames{"Xposition", "Yposition", "Zposition",
                                                        "Xrotation", "Yrotation", "Zrotation"};

struct Line {
  std::size_t number = 0;               // 1-based
  std::vector<std::string_view> words;  // split at spaces and tabs
};

// The text's lines, each split into words (a carriage return before the newline is a space).
std::vector<Line> split_lines(std::string_view text) {
  std::vector<Line> lines;
  std::size_t number = 0, start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    ++number;
    const std::string_view line = text.substr(start, end - start);
    Line l;
    l.number = number;
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
      std::size_t j = i;
      while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
      if (j > i) l.words.push_back(line.substr(i, j - i));
      i = j;
    }
    if (!l.words.empty()) lines.push_back(std::move(l));
    start = end + 1;
  }
  return lines;
}

struct JointChannels {
  std::vector<int> channels;  // indices into kChannelNames, in file order
  std::size_t first = 0;      // its first number in a frame line
};

class BvhReader {
 public:
  BvhReader(std::string_view text, const std::string& path) : path_(path), lines_(split_lines(text)) {}

  MotionTake read() {
    expect_word("HIERARCHY");
    ++at_;
    while (at_ < lines_.size() && word(0) == "ROOT") read_joint(-1);
    if (take_.joints.empty()) fail(here(), "expected ROOT after HIERARCHY" + found());
    expect_word("MOTION");
    ++at_;
    read_motion();
    return std::move(take_);
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw MotionFileError(path_ + ":" + std::to_string(line) + ": " + what);
  }
  std::size_t here() const { return at_ < lines_.size() ? lines_[at_].number : last_line(); }
  std::size_t last_line() const { return lines_.empty() ? 1 : lines_.back().number; }
  std::string_view word(std::size_t i) const {
    if (at_ >= lines_.size() || i >= lines_[at_].words.size()) return {};
    return lines_[at_].words[i];
  }
  std::string found() const {
    if (at_ >= lines_.size()) return ", found the end of the file";
    return ", found '" + cut_for_message(lines_[at_].words[0]) + "'";
  }
  void expect_word(std::string_view w) const {
    if (word(0) != w) fail(here(), "expected " + std::string(w) + found());
  }
  // A line that is exactly `w` (an opening or closing brace).
  void expect_line(std::string_view w, const std::string& after) {
    if (word(0) != w || lines_[at_].words.size() != 1)
      fail(here(), "expected '" + std::string(w) + "' " + after + found());
    ++at_;
  }

  double number(std::string_view text, std::size_t line, const std::string& what) const {
    double v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec == std::errc::result_out_of_range)
      fail(line, what + " '" + cut_for_message(text) + "' is not a finite number");
    if (ec != std::errc() || end != text.data() + text.size())
      fail(line, what + " '" + cut_for_message(text) + "' is not a number");
    if (!std::isfinite(v)) fail(line, what + " '" + cut_for_message(text) + "' is not a finite number");
    return v;
  }

  Vec3 read_offset(const std::string& of) {
    expect_word("OFFSET");
    const Line& l = lines_[at_];
    if (l.words.size() != 4)
      fail(l.number, "OFFSET of " + of + " needs three numbers, found " + std::to_string(l.words.size() - 1));
    Vec3 v;
    for (int k = 0; k < 3; ++k) v[k] = number(l.words[static_cast<std::size_t>(k) + 1], l.number, "OFFSET of " + of);
    ++at_;
    return v;
  }

  JointChannels read_channels(const std::string& of) {
    JointChannels jc;
    jc.first = numbers_per_frame_;
    if (word(0) != "CHANNELS") return jc;  // a joint without channels keeps its rest in every frame
    const Line& l = lines_[at_];
    if (l.words.size() < 2) fail(l.number, "CHANNELS of " + of + " needs a count");
    const std::string_view count_text = l.words[1];
    int count = -1;
    const auto [end, ec] = std::from_chars(count_text.data(), count_text.data() + count_text.size(), count);
    if (ec != std::errc() || end != count_text.data() + count_text.size() || count < 0 || count > 6)
      fail(l.number, "CHANNELS of " + of + ": '" + cut_for_message(count_text) + "' is not a count from 0 to 6");
    const std::size_t names = l.words.size() - 2;
    if (names != static_cast<std::size_t>(count))
      fail(l.number, "CHANNELS of " + of + " says " + std::to_string(count) + " but names " + std::to_string(names));
    for (std::size_t i = 2; i < l.words.size(); ++i) {
      int c = -1;
      for (std::size_t k = 0; k < kChannelNames.size(); ++k)
        if (l.words[i] == kChannelNames[k]) c = static_cast<int>(k);
      if (c < 0)
        fail(l.number, "CHANNELS of " + of + ": unknown channel '" + cut_for_message(l.words[i]) +
                           "' (Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation)");
      for (const int seen : jc.channels)
        if (seen == c)
          fail(l.number,
               "CHANNELS of " + of + " names " + std::string(kChannelNames[static_cast<std::size_t>(c)]) + " twice");
      jc.channels.push_back(c);
    }
    numbers_per_frame_ += jc.channels.size();
    ++at_;
    return jc;
  }

  // ROOT or JOINT at the current line, and everything under it, without recursion (a file cannot overflow the
  // stack however deep its hierarchy).
  void read_joint(int root_parent) {
    std::vector<int> open;  // the joints whose '}' is still to come
    int parent = root_parent;
    bool first = true;
    while (first || !open.empty()) {
      const std::string_view w = word(0);
      if (first || w == "JOINT") {
        if (take_.joints.size() >= kMaxMotionJoints)
          fail(here(), "more than " + std::to_string(kMaxMotionJoints) + " joints");
        const Line& l = lines_[at_];
        if (l.words.size() < 2) fail(l.number, std::string(w) + " needs a name");
        std::string name;
        for (std::size_t i = 1; i < l.words.size(); ++i) {
          if (i > 1) name += ' ';
          name += l.words[i];
        }
        first = false;
        ++at_;
        expect_line("{", "after " + std::string(w) + " " + cut_for_message(name));
        MotionJoint j;
        j.name = name;
        j.parent = parent;
        j.rest.t = read_offset(name);
        channels_.push_back(read_channels(name));
        take_.joints.push_back(std::move(j));
        parent = static_cast<int>(take_.joints.size()) - 1;
        open.push_back(parent);
      } else if (w == "End" && word(1) == "Site" && lines_[at_].words.size() == 2) {
        if (parent < 0) fail(here(), "End Site outside a joint");
        ++at_;
        expect_line("{", "after End Site");
        take_.joints[static_cast<std::size_t>(parent)].end_sites.push_back(read_offset("End Site"));
        expect_line("}", "closing End Site");
      } else if (w == "}" && lines_[at_].words.size() == 1) {
        ++at_;
        open.pop_back();
        parent = open.empty() ? root_parent : open.back();
      } else {
        fail(here(), "expected JOINT, End Site or '}'" + found());
      }
    }
  }

  void read_motion() {
    // Frames: N
    if (word(0) != "Frames:" || lines_[at_].words.size() != 2) fail(here(), "expected 'Frames: COUNT'" + found());
    const Line& fl = lines_[at_];
    std::size_t frames = 0;
    const std::string_view ft = fl.words[1];
    const auto [end, ec] = std::from_chars(ft.data(), ft.data() + ft.size(), frames);
    if (ec != std::errc() || end != ft.data() + ft.size() || frames == 0)
      fail(fl.number, "Frames: '" + cut_for_message(ft) + "' is not a count of at least 1");
    const std::size_t frames_line = fl.number;
    ++at_;
    if (word(0) != "Frame" || word(1) != "Time:" || lines_[at_].words.size() != 3)
      fail(here(), "expected 'Frame Time: SECONDS'" + found());
    const Line& tl = lines_[at_];
    const double frame_time = number(tl.words[2], tl.number, "Frame Time");
    if (!(frame_time > 0)) fail(tl.number, "Frame Time " + cut_for_message(tl.words[2]) + " is not above 0");
    ++at_;
    const std::size_t lines_left = lines_.size() - at_;
    if (lines_left != frames)
      fail(lines_left < frames ? last_line() : lines_[at_ + frames].number,
           "Frames says " + std::to_string(frames) + " (line " + std::to_string(frames_line) + ") but " +
               std::to_string(lines_left) + " frame line" + (lines_left == 1 ? " follows" : "s follow"));
    const std::size_t joints = take_.joints.size();
    if (frames > kMaxMotionNumbers / std::max<std::size_t>(1, std::max(numbers_per_frame_, joints)))
      fail(frames_line, "more than " + std::to_string(kMaxMotionNumbers) + " numbers");
    take_.frame_time = frame_time;
    take_.frames = frames;
    take_.poses.resize(frames * joints);
    std::vector<double> values(numbers_per_frame_);
    for (std::size_t f = 0; f < frames; ++f, ++at_) {
      const Line& l = lines_[at_];
      if (l.words.size() != numbers_per_frame_)
        fail(l.number, "frame " + std::to_string(f) + " has " + std::to_string(l.words.size()) +
                           " numbers, CHANNELS name " + std::to_string(numbers_per_frame_));
      for (std::size_t i = 0; i < values.size(); ++i)
        values[i] = number(l.words[i], l.number, "number " + std::to_string(i + 1));
      for (std::size_t j = 0; j < joints; ++j) take_.poses[f * joints + j] = local_of(j, values.data());
    }
  }

  RigTForm local_of(std::size_t j, const double* values) const {
    RigTForm out = take_.joints[j].rest;
    const JointChannels& jc = channels_[j];
    for (std::size_t i = 0; i < jc.channels.size(); ++i) {
      const int c = jc.channels[i];
      const double v = values[jc.first + i];
      if (c < 3) {
        out.t[c] += v;
      } else {
        Vec3 axis(0.0);
        axis[c - 3] = 1.0;
        out.r = out.r * glm::angleAxis(glm::radians(v), axis);  // listed first, applied outermost
      }
    }
    return out;
  }

  const std::string& path_;
  std::vector<Line> lines_;
  std::size_t at_ = 0;
  MotionTake take_;
  std::vector<JointChannels> channels_;
  std::size_t numbers_per_frame_ = 0;
};

}  // namespace

MotionTake parse_bvh(std::string_view text, const std::string& path) { return BvhReader(text, path).read(); }

}  // namespace kf
