#pragma once
// Animation files (docs/formats.md): JSON v1 and the course's classic text format.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "engine/io/file_io.h"
#include "engine/runtime/animation_snapshot.h"
#include "engine/runtime/frame.h"
#include "engine/runtime/playback_range.h"
#include "engine/runtime/segment_timing.h"

namespace kf {

struct Animation {
  std::vector<Keyframe> keyframes;
  std::optional<int> steps_per_segment;
  Interpolation interpolation = Interpolation::linear;
  // Each keyframe's own `steps` and `ease` (docs/formats.md): empty when no keyframe has either, else one per
  // keyframe.
  std::vector<KeyTiming> timing;
  // Optional "playback_mode" and "range" (docs/formats.md): how `y` plays; without them, once over 0 .. n-1.
  PlaybackMode playback_mode = PlaybackMode::once;
  std::optional<KeyRange> range;
  // Optional "scene" (docs/formats.md): the glTF file of a scene of your own, as written (relative to the
  // animation file); empty for the robots.
  std::string scene;
  // Not in the file: what a node keeps where none of the shown keyframes holds a key of it (the scene's own pose);
  // empty: the identity. Used where the keys are filled in (keyframe_values).
  Frame rest;
  bool timed() const;     // some keyframe has its own steps or a non-linear ease
  bool has_gaps() const;  // some keyframe leaves a node out
};

// One line naming the file, the line (or JSON position) and the problem: "FILE:LINE: problem".
class AnimationFileError : public FileError {
 public:
  using FileError::FileError;
};

enum class AnimationFormat { json, classic };

// Chosen by extension when writing: ".txt" is classic, anything else JSON.
AnimationFormat format_for_path(const std::string& path);

// Parse text that came from `path` (used in messages, and to find a glTF file's external buffers); a byte-order
// mark at its start is skipped. JSON, classic text or glTF (.gltf or .glb, by content: engine/anim/gltf_import.h,
// its first animation). Throws AnimationFileError. `notes`, when given, gets a line for each thing a glTF import
// ignored.
// `rest`, when given, is the scene's own pose for a node that a glTF file neither has nor animates (without it,
// the robots' rest pose, or the identity for a node the robots lack).
Animation parse_animation(std::string_view text, const std::string& path, const std::vector<std::string>& nodes,
                          std::vector<std::string>* notes = nullptr, const Frame* rest = nullptr);
Animation read_animation_file(const std::string& path, const std::vector<std::string>& nodes,
                              std::vector<std::string>* notes = nullptr, const Frame* rest = nullptr);
// A glTF path by extension (.gltf, .glb): Keyframer reads these and writes none of them (keyframer-gltf exports).
bool is_gltf_path(const std::string& path);
// The two readers parse_animation chooses between (exposed for the fuzzers). The JSON reader is simdjson's
// On-Demand parser (engine/anim/animation_json.cpp).
Animation parse_json_animation(std::string_view text, const std::string& path, const std::vector<std::string>& nodes);
// The calling thread's buffer that the JSON reader parses in: a text that lies in it with kJsonPadding bytes after
// it is read where it lies; any other text is copied into it first.
std::vector<char>& json_text_buffer();
inline constexpr std::size_t kJsonPadding = 64;  // simdjson::SIMDJSON_PADDING
// Frees the calling thread's buffer and the JSON parser's memory (about six times the text) when the buffer holds
// more than `keep` bytes: what a big file needed is not kept once its keyframes are read.
void release_json_memory(std::size_t keep);
inline constexpr std::size_t kJsonKeepBytes = 8u << 20;  // read_animation_file keeps what an 8 MiB file needs
Animation parse_classic_animation(std::string_view text, const std::string& path,
                                  const std::vector<std::string>& nodes);

std::string format_animation(const Animation& anim, const std::vector<std::string>& nodes, AnimationFormat format);

// A read quaternion is normalised, unless it already is to within rounding (so our own files read back bit for
// bit); a zero one is nothing (an error for the reader). Both readers use it.
std::optional<Quat> normalised_quat(double w, double x, double y, double z);

// Every keyframe with each node's value in it, where a keyframe leaves nodes out (docs/manual.md, "Keys of one node
// at a time"): the keyframes as they are when every keyframe holds every node.
std::vector<Frame> keyframe_values(const Animation& anim);

// An animation of keyframes at whole playback steps (`steps` increasing from 0, one per keyframe): keyframes -1
// and n repeat the first and the last, S is the most common segment length and a segment of another length has its
// own steps. One keyframe is a still pose held for one step. Throws AnimationFileError naming `where` for more
// than kMaxKeyframes keyframes or a segment longer than kMaxStepsPerSegment.
Animation animation_at_steps(std::vector<Frame> keys, const std::vector<std::int64_t>& steps, const std::string& where);

// Atomic (write_file_atomically). Throws AnimationFileError; on failure the old file is intact and no temporary
// is left. Returns one line to say, or "": the classic format, given keyframes that leave nodes out, writes each
// node's value in each keyframe and says so.
std::string write_animation_file(const std::string& path, const Animation& anim, const std::vector<std::string>& nodes,
                                 const WriteOptions& options = {});

// The scene a JSON animation file names ("scene"), resolved against the file's folder; "" when it names none, or
// is not a JSON animation (its reader then says what is wrong). Reads the file, then scene_named_in.
std::string scene_named_by(const std::string& animation_path);
// The same of a file's text (parsed only as far as the field), `animation_path` the folder it resolves against.
std::string scene_named_in(std::string_view text, const std::string& animation_path);
// The scene a program opens: `scene_option` (--scene) when given, else the one the animation file names.
std::string scene_for(const std::string& animation_path, const std::string& scene_option);
// `scene_path` as an animation file at `animation_path` names it: relative to the file's folder.
std::string scene_relative_to(const std::string& scene_path, const std::string& animation_path);
// A JSON string literal (quotes, backslashes and control characters escaped; other UTF-8 as it is).
std::string json_quote(std::string_view text);

// Shortest text that reads back as the same double.
std::string format_double(double value);

// Limits that keep a hostile file from exhausting memory or the stack.
inline constexpr std::size_t kMaxKeyframes = 1'000'000;
inline constexpr int kMaxJsonDepth = 16;
inline constexpr int kMinStepsPerSegment = 1;
inline constexpr int kMaxStepsPerSegment = 1'000'000;

}  // namespace kf
