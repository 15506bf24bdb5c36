#pragma once
// The Editor: owns the scene, keyframes, clock, view, manipulation state and undo history, and takes input
// events. It knows no window system: the GLFW app and the headless script runner both drive it.
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include "editor/dope_sheet.h"
#include "editor/editor_state.h"
#include "editor/gesture.h"
#include "editor/key_table.h"
#include "engine/anim/animation_file.h"
#include "engine/anim/keyframe_list.h"
#include "engine/anim/motion.h"
#include "engine/anim/scene_frame.h"
#include "engine/math/two_bone_ik.h"
#include "engine/render/frame_renderer.h"
#include "engine/runtime/animation_snapshot.h"
#include "engine/runtime/playback_clock.h"
#include "engine/runtime/sampler.h"
#include "engine/scene/gltf_scene.h"
#include "engine/scene/robot_scene.h"

namespace kf {

struct EditorOptions {
  std::string animation_path = "animation.json";
  // A scene of your own (docs/manual.md, "A scene of your own"): the glTF file the editor opens; "" for the robots.
  std::string scene_path;
  int width = 512;
  int height = 512;
};

class Editor {
 public:
  // `renderer` serves picking and screenshots; it may be null (then 'p' clicks pick nothing and 's' refuses).
  // Opens options.scene_path; throws SceneFileError (one line) when it cannot.
  Editor(EditorOptions options, std::ostream& out, FrameRenderer* renderer);

  void key(const KeyPress& key);
  void mouse_down(MouseButton button, int x, int y, bool shift);
  void mouse_move(int x, int y);
  void mouse_up(MouseButton button, int x, int y);
  void tick(int steps = 1);
  void resize(int width, int height);

  // What to draw now. The draw list lives in the editor until the next call.
  FrameDesc frame_desc();

  // Read the animation file at start (--load); false (with a message) when it fails.
  bool load_animation();

  // Where `w` writes: the animation file, or for a glTF one (.gltf, .glb: read, never written) NAME.json beside it.
  std::string write_path() const;
  // Autosave (docs/manual.md, "Autosave"): NAME.autosave.EXT beside the file `w` writes.
  std::string autosave_path() const;
  // True when the keyframes have unsaved changes that the last autosave does not hold.
  bool autosave_due() const;
  // Writes the autosave (atomically) and says so in one line (or why not). Returns whether it wrote.
  bool autosave();
  // At start: one line when an autosave newer than the animation file exists (it is never loaded silently).
  void report_autosave();
  // --recover: read the autosave instead of the file; `w` still writes the file. False (with a line) on failure.
  bool recover();
  // At start: --recover reads the autosave, --load the file; otherwise a newer autosave is reported.
  void start(bool load, bool recover);

  // After a lost device: write the keyframes beside the animation file (NAME.recovery.EXT); returns the path
  // written, or nothing (with the reason printed) when there was nothing to save or the write failed.
  std::optional<std::string> save_recovery();

  // The timeline: make keyframe `index` (0-based in the list) current and show it, as '>' / '<' do.
  void select_keyframe(std::size_t index);
  // Scrubbing: show the interpolated pose at t (clamped to the shown range) without changing any keyframe.
  // Needs 4 keyframes and no playback; false (and nothing changes) otherwise.
  bool scrub(double t);
  // The timeline: drag keyframe `index` (0-based in the list; keyframes 1 .. n-2) to playback step `step`, in whole
  // steps; the segments on both sides change, the total does not. A drag is one undo step (end_keyframe_drag
  // closes it). False, and nothing changes, where the keyframe cannot move there.
  bool drag_keyframe_to_step(std::size_t index, std::int64_t step);
  void end_keyframe_drag();
  // The timing playback follows now: the keyframes' own steps and eases with S. Kept until the list's revision or
  // S changes (the HUD asks every frame); the reference holds until the next edit.
  const SegmentTiming& timing() const;
  // The timeline step being shown while playing (docs/manual.md, "Seeing motion": the mode and the range map the
  // steps played onto it), and how many steps have been played since `y`.
  std::int64_t playback_step() const { return motion_.range_playback.timeline_step(clock_.step()); }
  std::int64_t playback_count() const { return clock_.step(); }
  PlaybackMode playback_mode() const { return motion_.mode; }
  // The range `y` plays: the one set with '[' and ']' where it still fits the list, else 0 .. n-1.
  KeyRange shown_range() const;
  // The range being played (while playing), else the shown range.
  KeyRange playing_range() const { return playing() ? motion_.range_playback.range() : shown_range(); }
  // Where ',' and '.' step from while stopped: the current keyframe's step until they move it.
  std::int64_t playhead() const;
  // ',' or '.' moved it off the current keyframe.
  bool playhead_stepped() const;
  bool onion_skins() const { return motion_.onion; }
  bool bones_visible() const { return ik_.show_bones; }
  bool motion_trail() const { return motion_.trail; }
  // How often the motion trail has been computed (it is kept until what it shows changes).
  int trail_computations() const { return motion_.trails.makes(); }
  const std::vector<MotionTrail>& trails() const;
  double playback_t() const;
  // The curve panel ('g'): whether it is shown, and the segment it shows (the one the current keyframe starts:
  // its list index and timing), if any.
  bool curve_panel_visible() const { return panels_.curve; }
  struct CurveSegment {
    std::size_t index;
    KeyTiming timing;
  };
  std::optional<CurveSegment> curve_segment() const;
  // The dope sheet ('r', editor_keys.cpp): whether it is shown, its rows and axis in pixels (dope_sheet.h), and the
  // key being dragged in time, if one is (its node, its keyframe's list index, the step it is shown at).
  bool dope_sheet_visible() const { return panels_.dope; }
  DopeSheetLayout dope_sheet_layout() const;
  struct DraggedKey {
    std::size_t node;
    std::size_t index;
    std::int64_t step;
  };
  std::optional<DraggedKey> dragged_key() const;
  // The mouse wheel over the dope sheet scrolls it one row a notch (positive: toward the first row).
  void wheel(int x, int y, int notches);
  // Where the HUD's lower panel begins (y, down from the top): the dope sheet's rows end above it. Without a HUD,
  // the window's height.
  void set_hud_panel_top(int y) { hud_panel_top_ = y; }
  // The scene posed as `snapshot` (timed by `timing`) shows step k, or timeline position t (playback and scrubbing:
  // into sampled_, no allocation).
  void pose_scene_at_playback_step();  // playback_ at playback_step(), through playback_sampler_
  void pose_scene_at(const AnimationSnapshot& snapshot, const SegmentTiming& timing, double t);
  // Print one line where the editor prints its messages.
  void print(const std::string& line) { say(line); }
  // What F12 (and the script line renderdoc-capture) does: the window sets it to trigger RenderDoc; without it the
  // answer says where captures work. `what` begins the line.
  void set_frame_capture(std::function<std::string()> capture) { frame_capture_ = std::move(capture); }
  std::string request_frame_capture(const std::string& what) const;

  // One status line for the HUD: eye, manipulation target and frame, picking, playback, t, S, unsaved.
  std::string status_line() const;
  bool help_visible() const { return panels_.help; }

  // State, for the HUD and tests.
  bool quit_requested() const { return quit_; }
  View eye() const { return eye_; }
  bool solid() const { return solid_; }
  bool picking_armed() const { return picking_armed_; }
  const SgRbtNode* picked() const { return picked_; }
  bool playing() const { return clock_.playing(); }
  const PlaybackClock& clock() const { return clock_; }
  const KeyframeList& keyframes() const { return keyframes_; }
  bool unsaved_changes() const { return document_.dirty; }
  std::size_t undo_depth() const { return history_.depth(); }
  bool world_sky() const { return world_sky_; }
  Interpolation interpolation() const { return interpolation_; }
  bool arcball_visible() const { return show_arcball_; }
  int width() const { return width_; }
  int height() const { return height_; }
  const Scene& scene() const { return scene_; }
  Frame scene_frame() const { return frame_from_scene(scene_.rbt_nodes); }
  const std::string& animation_path() const { return options_.animation_path; }
  std::string eye_name() const;
  // The help panel's lines, grouped (every group's lines together, groups in kKeyGroups order, rows in table
  // order within a group), and the same as one line for `h` on the console.
  static std::vector<HelpEntry> help_entries();
  static std::string help_text();
  static constexpr const char* kMouseHelp = "left rotate, right move x/y, middle or shift+left move z";
  static const std::vector<KeyBinding>& key_table();

 private:
  // An undo step stores what changed, not the document: the edit that puts the keyframe list back (nothing, one
  // frame inserted, erased or overwritten, or, for 'i', the whole old list), and the small state around it.
  struct ListEdit {
    enum class Kind {
      none,
      insert,
      erase,
      overwrite,
      replace_all,
      retime,
      retime_all,
      splice,
      sequence
    } kind = Kind::none;
    std::size_t index = 0;
    std::vector<Keyframe> frames;   // insert, overwrite: the one frame; replace_all: every frame; splice: put in
    std::vector<KeyTiming> timing;  // insert: the one; retime: from `index` on (one or two); *_all: every one
    std::size_t removed = 0;        // splice: how many keyframes from `index` on it replaces
    std::vector<ListEdit> parts;    // sequence: edits applied in this order (a dope-sheet move: two splices)
  };
  struct UndoStep {
    ListEdit edit;
    std::optional<std::size_t> current;
    Frame scene;
    bool dirty;
    Interpolation interpolation;
    int steps_per_segment;
    PlaybackMode mode;
    std::optional<KeyRange> range;
  };
  // Where a drag acts: the target node, its auxiliary frame, and how M is inverted.
  struct DragFrame {
    SgRbtNode* target = nullptr;
    RigTForm aux;                        // A, in world coordinates
    std::optional<Vec3> arcball_centre;  // world; set when an arcball is in use
    bool invert_all = false;             // world-sky: invert rotation and translation
    bool invert_rotation = false;        // ego motion: invert the rotation only
  };

  // keys: one handler per row of key_table()
  void key_view();
  void key_shading();
  void key_help();
  void key_curve_panel();
  void key_ik();
  // IK posing: a press on a chain's end starts an IK drag (false, with a line said, when the picked node is none);
  // each move solves again from the pose at the press; the chain and the target go into the frame.
  bool ik_press(int x, int y);
  // Bones ('b'): the joints of the scene's skins (frame indices), their lines and dots, and the joint whose dot is
  // within 6 pixels of a click (null when none, or bones are hidden).
  void key_bones();
  const std::vector<std::size_t>& bone_joints() const { return ik_.joints; }
  void find_bone_joints();  // once, when the scene is read (its skins never change)
  void add_bones_overlay(FrameDesc& desc);
  SgRbtNode* bone_at(int x, int y) const;
  void key_frame_capture() { say(request_frame_capture("f12")); }
  void key_faster();
  void key_slower();
  void key_pick();
  void key_arcball();
  void key_sky_frame();
  void key_interpolation();
  void key_mirror();
  void key_copy_pose();
  void key_paste_pose();
  void key_lengthen() { retime_current(+10); }
  void key_shorten() { retime_current(-10); }
  void key_ease();
  void key_onion();
  void key_trail();
  void key_mode();
  void key_range_start() { set_range_end(true); }
  void key_range_end() { set_range_end(false); }
  void set_range_end(bool start);
  void key_step_back() { step_playhead(-1); }
  void key_step_forward() { step_playhead(+1); }
  void step_playhead(int delta);
  std::string range_text() const;
  // Onion-skin ghosts and motion trails into the frame.
  void add_motion(FrameDesc& desc);
  void retime_current(int delta);
  // +/-: S and every keyframe's own count by `delta` (never below 1); false when nothing could change.
  bool change_every_segment(int delta);
  // The list index of the current keyframe when it starts a shown segment (keyframes 0 .. n-2); else says why.
  std::optional<std::size_t> current_segment_start(const char* key);
  // A left press on the curve panel: true when the panel takes it (a handle grabbed, or a refusal said).
  bool curve_panel_press(int x, int y);
  std::string segment_text(std::size_t list_index) const;
  void key_next() { key_advance(true); }
  void key_previous() { key_advance(false); }
  void key_copy_to_scene();
  void key_update();
  void key_advance(bool forward);
  void key_delete();
  void key_new();
  // Keys of one node ('K', 'D': editor_keys.cpp): the shown keyframe at step k, if one is there; what K keys.
  void key_key();
  void key_unkey();
  void key_dope_sheet();
  std::optional<int> keyframe_at_step(std::int64_t k) const;
  std::string picked_key_name() const;
  // The list edits keys make, without undo: a key of `node` (SIZE_MAX: every node) from `values` at step k, into
  // the keyframe there or a new one splitting its segment (returns its list index); a key taken out of the
  // keyframe at `index`, the keyframe removed when left without keys (returns whether it was).
  std::size_t put_key(std::int64_t k, std::size_t node, const Frame& values);
  bool take_key(std::size_t index, std::size_t node);
  // The splice that puts positions [lo, hi) back after `edit` changes them (and no position outside them); runs
  // `edit`.
  template <typename F>
  ListEdit splice_back(std::size_t lo, std::size_t hi, F&& edit);
  // One undo step for an edit of list positions [lo, hi) alone (K, D): runs `edit`, then pushes the splice back.
  template <typename F>
  void edit_window(std::size_t lo, std::size_t hi, F&& edit);
  // A left press on the dope sheet: true when it takes it (a name picked, a key grabbed, or a refusal said).
  bool dope_sheet_press(int x, int y);
  void move_key(std::size_t node, std::size_t index, std::int64_t from, std::int64_t to);
  void key_read();
  void key_write();
  bool load_from(const std::string& path, const char* what);
  void remove_autosave();
  Animation current_animation() const;
  void key_play();
  void key_escape();
  void key_screenshot();
  void undo();
  void redo();
  void step_history(History<UndoStep>::Side side);

  // helpers
  void say(const std::string& line);
  // "robot1" or "robot2" when `node` is that robot or one of its parts; nothing otherwise.
  std::optional<std::string> robot_holding(const SgRbtNode* node) const;
  bool refuse_while_playing(const std::string& what);
  // Before a change: `edit` is what will undo its effect on the keyframe list.
  void push_undo(ListEdit edit);
  void push_undo();  // a change that leaves the list as it is (the scene, the mode, the cursor)
  void push_step(UndoStep step);
  UndoStep step_before(ListEdit edit) const;
  ListEdit apply(ListEdit edit);  // returns the edit that reverses it
  void show_current();
  std::string position_text() const;
  RigTForm eye_world() const;
  // A node's world RBT: the rigid part of its world matrix.
  RigTForm node_world(const SgRbtNode* node) const;
  // The node above `node` whose scale is not uniform (a drag on `node` is refused), or null.
  const SgRbtNode* non_uniform_above(const SgRbtNode* node) const;
  SgRbtNode* eye_node() const;
  std::optional<DragFrame> drag_frame() const;
  double arcball_scale(const Vec3& centre_world) const;

  EditorOptions options_;
  std::ostream& out_;
  FrameRenderer* renderer_;
  Scene scene_;
  Frame rest_ = frame_from_scene(scene_.rbt_nodes);  // the scene as opened: a glTF import's pose for what it lacks
  KeyframeList keyframes_;
  PlaybackClock clock_;
  AnimationSnapshot playback_;
  SegmentTiming playback_timing_;            // taken with playback_, rebuilt when +/- change the counts while playing
  std::optional<Sampler> playback_sampler_;  // reads playback_ with playback_timing_: made again with either
  Frame sampled_;                            // the pose playback and scrubbing sample into
  // The list as a snapshot (its gaps filled in: AnimationSnapshot), what scrubbing, trails and a keyframe's values
  // read: for the list's revision, the mode and S.
  mutable Cached<std::tuple<std::uint64_t, Interpolation, int>, AnimationSnapshot> list_snapshot_;
  const AnimationSnapshot& list_snapshot() const;
  // Every node's value at the keyframe at list position `index`: the keyframe itself when it holds every node.
  Frame keyframe_values(std::size_t index) const;
  Interpolation interpolation_ = Interpolation::linear;

  // Seeing motion: the playback mode and range ('l', '[', ']'), what is being played, the stopped playhead
  // (',' and '.', kept while the list, the current keyframe and the range stay the same), ghosts and trails
  // (editor_motion.cpp).
  struct MotionView {
    PlaybackMode mode = PlaybackMode::once;
    std::optional<KeyRange> range;
    RangePlayback range_playback;
    // The playhead ',' and '.' left: for the list's revision, the current keyframe and the range.
    Cached<std::tuple<std::uint64_t, std::optional<std::size_t>, std::optional<KeyRange>>, std::int64_t> playhead;
    bool onion = false;
    bool trail = false;
    std::vector<DrawItem> ghost_list;
    std::vector<MeshDraw> mesh_ghosts;
    std::vector<DrawItem> marker_list;
    // The trails: for the list's revision, S, the mode, the range and the nodes.
    Cached<std::tuple<std::uint64_t, int, Interpolation, KeyRange, std::vector<std::size_t>>, std::vector<MotionTrail>>
        trails;
  };
  MotionView motion_;
  GhostPoser ghost_poser_{scene_};

  int width_;
  int height_;
  View eye_ = kSkyView;
  bool solid_ = false;
  bool show_arcball_ = true;
  // The panels over the scene: the help text ('h') and the curve panel ('g', editor_timing.cpp).
  struct Panels {
    bool help = false;
    bool curve = false;
    bool dope = false;  // the dope sheet ('r', editor_keys.cpp)
  };
  Panels panels_;
  std::size_t dope_scroll_ = 0;                          // the dope sheet's first row shown
  int hud_panel_top_ = std::numeric_limits<int>::max();  // set by the HUD each frame
  // IK posing ('k', editor_ik.cpp; the drag itself is an IkGesture) and the bones drawn over the scene ('b',
  // editor_bones.cpp).
  struct IkView {
    bool on = false;
    bool show_bones = false;
    std::vector<std::vector<glm::vec3>> bone_lines;
    std::vector<std::size_t> joints;  // the skins' joints (frame indices, in frame order)
    std::vector<char> is_joint;       // per frame index: whether it is one of them
  };
  IkView ik_;
  bool world_sky_ = true;
  bool picking_armed_ = false;
  SgRbtNode* picked_ = nullptr;
  // The file: whether the keys changed since it was saved, what the last autosave held, whether a quit with unsaved
  // changes was warned about (editor_files.cpp).
  using DocumentState = std::tuple<std::uint64_t, Interpolation, PlaybackMode, std::optional<KeyRange>>;
  DocumentState document_state() const { return {keyframes_.revision(), interpolation_, motion_.mode, motion_.range}; }
  struct Document {
    bool dirty = false;
    std::optional<DocumentState> autosaved;  // nothing: no autosave since the last save
    bool quit_warned = false;
  };
  Document document_;
  std::function<std::string()> frame_capture_;
  bool quit_ = false;

  // The gesture that holds the mouse, from the press that started it to the release that ends it; null between.
  // Each is a class of its feature's file, with its own undo step (UndoOnce).
  std::unique_ptr<Gesture> gesture_;
  class ShapeDrag;        // manipulation.cpp: turns and moves with the mouse's buttons
  class IkGesture;        // editor_ik.cpp: an end dragged, the chain solved
  class CurveHandleDrag;  // editor_timing.cpp: a curve panel handle
  class KeyframeDrag;     // editor_timing.cpp: a timeline mark dragged in time (the HUD drives it)
  class KeyTimeDrag;      // editor_keys.cpp: a dope sheet key dragged in time

  // ctrl+c: a robot's nine joints (with the robot they came from), or all RBTs of the scene.
  struct PoseClip {
    std::optional<std::string> robot;  // nothing: the whole scene
    std::vector<RigTForm> rbts;
    // A scene of your own's subtree: its top node's name and every node's local RBT by name.
    std::optional<std::string> top;
    std::vector<std::pair<std::string, RigTForm>> named;
  };
  std::optional<PoseClip> clipboard_;

  History<UndoStep> history_{1000};
  SceneDraws draws_;  // what frame_desc() draws, kept until the next call
};

}  // namespace kf
