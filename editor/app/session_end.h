#pragma once
// How an editing session that cannot go on ends, in the window and headless alike: a lost device, any other
// Vulkan failure, or anything else that escapes the session (the swapchain failing to be made again, for one; an
// x11-shm presenter that fails on a resize is replaced by the swapchain instead, in WindowApp). One line
// on stderr naming why, the keyframes saved beside the file (NAME.recovery.EXT, as the editor's recovery does),
// and the exit status of its kind: 3 for a Vulkan failure, 6 for anything else (README, "Exit statuses").
#include <cstdio>
#include <exception>

#include "editor/editor.h"
#include "engine/cli/exit_status.h"
#include "engine/render/vk_check.h"

namespace kf {

inline int end_session_saving(Editor& editor, const std::exception& e) {
  const auto* vk = dynamic_cast<const VulkanError*>(&e);
  if (vk && vk->result() == VK_ERROR_DEVICE_LOST) {
    std::fprintf(stderr, "keyframer: the Vulkan device was lost (%s); saving the keyframes and exiting\n", e.what());
  } else if (vk) {
    std::fprintf(stderr, "keyframer: Vulkan error: %s; saving the keyframes and exiting\n", e.what());
  } else {
    std::fprintf(stderr, "keyframer: %s; saving the keyframes and exiting\n", e.what());
  }
  editor.save_recovery();
  return vk ? kExitNoVulkan : kExitFailure;  // no report_validation: a failed device may be unusable
}

}  // namespace kf
