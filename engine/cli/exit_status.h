#pragma once
// The exit statuses of every Keyframer program (docs/manual.md, "Exit statuses"), and the one place that turns an
// exception into a line and a status: run_main for a program, ending_for for anything that ends a session
// (editor/app/session_end.h).
#include <cstdint>
#include <exception>
#include <functional>
#include <string>

namespace kf {

struct Program;

inline constexpr int kExitOk = 0;
inline constexpr int kExitScript = 1;      // a script error, or for the tools an input file they cannot use
inline constexpr int kExitUsage = 2;       // a wrong command line
inline constexpr int kExitNoVulkan = 3;    // no usable Vulkan device, or a Vulkan failure
inline constexpr int kExitValidation = 4;  // validation errors were reported
inline constexpr int kExitNoWindow = 5;    // no display for a window
inline constexpr int kExitFailure = 6;     // anything else: a file that cannot be written, no memory, a bug

// How an exception ends a program: its status and the line that says why (without the program's name).
struct Ending {
  int status;
  std::string line;
};
// No Vulkan device or a Vulkan failure (a lost device named so): 3; no memory and anything else: 6.
Ending ending_for(const std::exception& e);

// Runs a program's `body` (its command line parsed inside it) and returns its status. A UsageError becomes
// "PROGRAM: what", the usage and 2; --help the usage on stdout and 0; any other exception one line "PROGRAM:
// what" and the status ending_for gives it. SIGXFSZ and SIGPIPE are ignored first, so a write limit or a reader
// that went away fails a write instead of ending the process.
int run_main(const Program& program, const std::function<int()>& body);
// The name of the program run_main runs, for lines printed far from main ("keyframer" before it).
const char* running_program();

// Validation errors (VulkanContext::validation_errors(), 0 without validation) turn a clean exit into
// kExitValidation, and the line says how many.
int report_validation(std::uint64_t validation_errors, int status);

}  // namespace kf
