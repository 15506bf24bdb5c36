#pragma once
// The exit statuses of every Keyframer program (README, "Exit statuses"), and the one place that turns an
// exception escaping main into a line and a status.
#include <cstdio>
#include <functional>

#include "engine/render/context.h"

namespace kf {

inline constexpr int kExitOk = 0;
inline constexpr int kExitScript = 1;      // a script error
inline constexpr int kExitUsage = 2;       // a wrong command line
inline constexpr int kExitNoVulkan = 3;    // no usable Vulkan device, or a Vulkan failure
inline constexpr int kExitValidation = 4;  // validation errors were reported
inline constexpr int kExitNoWindow = 5;    // no display for a window
inline constexpr int kExitFailure = 6;     // anything else: a file that cannot be written, no memory, a bug

// Runs `body` and returns its status; an exception that escapes it becomes one line "PROGRAM: what" and the
// status of its kind (no Vulkan device or a Vulkan failure: 3; anything else: 6). SIGXFSZ is ignored first, so
// a write limit fails a write instead of ending the process.
int run_main(const char* program, const std::function<int()>& body);

// With validation on, any error turns a clean exit into kExitValidation (and says how many).
inline int report_validation(const VulkanContext& ctx, int status) {
  const auto errors = ctx.message_count(Severity::error);
  if (!ctx.validating() || errors == 0) return status;
  std::fprintf(stderr, "keyframer: %llu Vulkan validation errors\n", static_cast<unsigned long long>(errors));
  return status == kExitOk ? kExitValidation : status;
}

}  // namespace kf
