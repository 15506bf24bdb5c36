#pragma once
// How an editing session that cannot go on ends, in the window and headless alike: a lost device, any other
// Vulkan failure, or anything else that escapes the session (the swapchain failing to be made again, for one; an
// x11-shm presenter that fails on a resize is replaced by the swapchain instead, in WindowApp). One line
// on stderr naming why, the keyframes saved beside the file (NAME.recovery.EXT, as the editor's recovery does),
// and the exit status of its kind, as every program's exceptions get it (ending_for: 3 for a Vulkan failure, 6
// for anything else; docs/manual.md, "Exit statuses").
#include <cstdio>
#include <exception>

#include "editor/editor.h"
#include "engine/cli/exit_status.h"

namespace kf {

inline int end_session_saving(Editor& editor, const std::exception& e) {
  const Ending end = ending_for(e);
  std::fprintf(stderr, "%s: %s; saving the keyframes and exiting\n", running_program(), end.line.c_str());
  editor.save_recovery();
  return end.status;  // no report_validation: a failed device may be unusable
}

}  // namespace kf
