#pragma once
// A motion capture take (docs/manual.md, "Motion capture"): a skeleton of named joints with their rest, and each
// joint's local transform in every frame, in the take's own units and axes (y up). A BVH file (engine/mocap/bvh.h)
// and an FBX file (engine/mocap/fbx.h) both read into one.
#include <cstddef>
#include <string>
#include <vector>

#include "engine/io/file_io.h"
#include "engine/math/rigtform.h"

namespace kf {

// One line: "FILE:LINE: problem" (FBX: "FILE: problem").
class MotionFileError : public FileError {
 public:
  using FileError::FileError;
};

struct MotionJoint {
  std::string name;
  int parent = -1;              // an earlier joint's index; -1 for a root
  RigTForm rest;                // the local transform at rest (BVH: its OFFSET, no turn)
  double scale = 1.0;           // its constant uniform scale, below its transform (BVH: 1)
  std::vector<Vec3> end_sites;  // End Site offsets under it (points of the skeleton that are no joint)
};

struct MotionTake {
  std::vector<MotionJoint> joints;  // parents before their children, in file order
  double frame_time = 0;            // seconds between frames (above 0)
  std::size_t frames = 0;           // at least 1
  std::vector<RigTForm> poses;      // frames x joints, frame by frame: each joint's local transform
  // The joint whose displacement moves the node it drives (docs/manual.md, "Motion capture"): BVH's (first)
  // ROOT; in an FBX file, the topmost joint whose translation moves (the hips under an armature's node).
  std::size_t root = 0;

  const RigTForm& local(std::size_t frame, std::size_t joint) const { return poses[frame * joints.size() + joint]; }
  // Each joint's local transform at `seconds` (clamped to the take): the frames either side lerped and slerped.
  void sample(double seconds, std::vector<RigTForm>& out) const;
  // The joints' world transforms of the local ones given (parents first): each joint's world origin and rotation
  // (its scale taken out).
  // `scales`, when given, gets each joint's scale from the root down (what its End Sites' offsets are scaled by).
  void world(const std::vector<RigTForm>& local, std::vector<RigTForm>& out,
             std::vector<double>* scales = nullptr) const;
  // The local transforms at rest.
  std::vector<RigTForm> rest() const;
  // The lowest y of the skeleton at rest: its joints' world origins and End Sites (a turn about +y keeps it).
  double lowest_rest_y() const;
};

// The most joints and numbers a take may have, so a hostile file cannot exhaust memory.
inline constexpr std::size_t kMaxMotionJoints = 10'000;
inline constexpr std::size_t kMaxMotionNumbers = 200'000'000;

// A BVH or FBX file by its extension (.bvh, .fbx; any case).
bool is_motion_path(const std::string& path);
// Reads either (BVH: engine/mocap/bvh.h; FBX: engine/mocap/fbx.h). Throws MotionFileError.
// (read_motion_bytes: a file's bytes for any of the readers, its FileError as a MotionFileError.)
std::string read_motion_bytes(const std::string& path);
MotionTake read_motion_file(const std::string& path, std::vector<std::string>* notes = nullptr);

}  // namespace kf
