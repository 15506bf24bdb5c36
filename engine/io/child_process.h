#pragma once
// A program started with an argument vector, never through a shell (posix_spawnp): a word of the vector is only
// that word, whatever quotes, spaces or $(...) it holds. Its stdin is a pipe we write into; its stderr is kept
// (on a thread, so a chatty child never blocks) for the one line that says why it failed.
#include <sys/types.h>

#include <string>
#include <string_view>
#include <thread>
#include <vector>

namespace kf {

class ChildProcess {
 public:
  // Starts argv[0] (looked up on the PATH). Throws std::runtime_error "cannot start PROGRAM: reason".
  explicit ChildProcess(const std::vector<std::string>& argv);
  ~ChildProcess();  // closes stdin and waits, if finish() was not called
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Writes all of `bytes` to the child's stdin; false once the child has stopped reading (it exited: EPIPE).
  bool write(std::string_view bytes);
  // Closes stdin, waits for the child. Empty when it exited 0; otherwise why: the last line it wrote on stderr
  // (cut to about 200 characters), or how it ended.
  std::string finish();
  // Ends the child now (SIGKILL: a render that failed part way wants no more of its output) and reaps it; its
  // stdin and stderr are closed. Nothing once finish() or terminate() has run.
  void terminate();

 private:
  void start_reader();  // the thread that keeps the child's stderr (std::system_error when none can start)

  pid_t pid_ = -1;
  int stdin_ = -1;
  int stderr_ = -1;
  std::string err_;
  std::thread reader_;
  bool finished_ = false;
  std::string program_;
};

// Whether `program` is an executable file in a folder of the PATH.
bool on_path(const char* program);

}  // namespace kf
