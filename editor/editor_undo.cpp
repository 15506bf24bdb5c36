// Undo by deltas: each step keeps the edit that puts the keyframe list back and the small state around it.
#include "editor/editor.h"
#include "engine/anim/scene_frame.h"

#include <algorithm>
#include <utility>

namespace kf {

Editor::UndoStep Editor::step_before(ListEdit edit) const {
  return {std::move(edit), keyframes_.current_index(), scene_frame(), document_.dirty,
          interpolation_,  clock_.steps_per_segment(), motion_.mode,  motion_.range};
}

void Editor::push_step(UndoStep step) { history_.record(std::move(step)); }

void Editor::push_undo(ListEdit edit) { push_step(step_before(std::move(edit))); }

void Editor::push_undo() { push_undo(ListEdit{}); }

Editor::ListEdit Editor::apply(ListEdit edit) {
  using Kind = ListEdit::Kind;
  ListEdit inverse;
  inverse.index = edit.index;
  switch (edit.kind) {
    case Kind::none: break;
    case Kind::insert:
      keyframes_.insert_at(edit.index, std::move(edit.frames.at(0)),
                           edit.timing.empty() ? KeyTiming{} : edit.timing[0]);
      inverse.kind = Kind::erase;
      break;
    case Kind::erase: {
      inverse.kind = Kind::insert;
      auto [frame, timing] = keyframes_.erase_at(edit.index);
      inverse.frames.push_back(std::move(frame));
      inverse.timing.push_back(timing);
      break;
    }
    case Kind::overwrite:
      inverse.kind = Kind::overwrite;
      inverse.frames.push_back(keyframes_.overwrite_at(edit.index, std::move(edit.frames.at(0))));
      break;
    case Kind::replace_all:
      inverse.kind = Kind::replace_all;
      keyframes_.swap_all(edit.frames, edit.timing);
      inverse.frames = std::move(edit.frames);
      inverse.timing = std::move(edit.timing);
      break;
    case Kind::retime:
      inverse.kind = Kind::retime;
      for (std::size_t k = 0; k < edit.timing.size(); ++k) {
        inverse.timing.push_back(keyframes_.set_timing(edit.index + k, edit.timing[k]));
      }
      break;
    case Kind::splice: {
      inverse.kind = Kind::splice;
      inverse.removed = edit.frames.size();
      auto gone = keyframes_.splice(edit.index, edit.removed, std::move(edit.frames), std::move(edit.timing));
      inverse.frames = std::move(gone.first);
      inverse.timing = std::move(gone.second);
      break;
    }
    case Kind::sequence:
      // Each part undone in turn gives the inverse of each; those undo the sequence in the opposite order.
      inverse.kind = Kind::sequence;
      for (ListEdit& part : edit.parts) inverse.parts.push_back(apply(std::move(part)));
      std::reverse(inverse.parts.begin(), inverse.parts.end());
      break;
    case Kind::retime_all:
      inverse.kind = Kind::retime_all;
      keyframes_.swap_timing(edit.timing);
      inverse.timing = std::move(edit.timing);
      break;
  }
  return inverse;
}

// Undo and redo are one move between the two stacks, in opposite directions.
void Editor::step_history(History<UndoStep>::Side side) {
  const std::string verb = side == History<UndoStep>::Side::undo ? "undo" : "redo";
  std::optional<UndoStep> taken = history_.take(side);
  if (!taken) return say(verb + ": nothing to " + verb);
  UndoStep& step = *taken;
  UndoStep back = step_before({});
  back.edit = apply(std::move(step.edit));
  history_.put_reverse(side, std::move(back));
  if (step.current) keyframes_.set_current_index(*step.current);
  frame_to_scene(step.scene, scene_.rbt_nodes);
  document_.dirty = step.dirty;
  interpolation_ = step.interpolation;
  clock_.set_steps_per_segment(step.steps_per_segment);
  motion_.mode = step.mode;
  motion_.range = step.range;
  say(verb + " done; " + position_text());
}

void Editor::undo() { step_history(History<UndoStep>::Side::undo); }

void Editor::redo() { step_history(History<UndoStep>::Side::redo); }

}  // namespace kf
