#include "engine/io/child_process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "engine/io/file_io.h"

extern char** environ;

namespace kf {

namespace {

constexpr std::size_t kMaxReasonChars = 200;

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

// The last line of what the child wrote, without its end of line, cut short.
std::string last_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  const auto nl = text.find_last_of('\n');
  if (nl != std::string::npos) text = text.substr(nl + 1);
  return cut_for_message(text, kMaxReasonChars);
}

}  // namespace

bool on_path(const char* program) {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  const std::string p = path;
  for (std::size_t start = 0; start <= p.size();) {
    const auto end = p.find(':', start);
    const std::string dir = p.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!dir.empty() && ::access((dir + "/" + program).c_str(), X_OK) == 0) return true;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return false;
}

ChildProcess::ChildProcess(const std::vector<std::string>& argv) : program_(argv.empty() ? "" : argv[0]) {
  if (argv.empty()) throw std::runtime_error("cannot start a program: no program named");
  int in[2] = {-1, -1}, err[2] = {-1, -1};
  // Close-on-exec, so the child holds only the ends dup2 gives it: it sees the end of its input when we close ours.
  if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(err, O_CLOEXEC) != 0) {
    const int e = errno;
    for (int fd : {in[0], in[1], err[0], err[1]}) {
      if (fd >= 0) ::close(fd);
    }
    throw std::runtime_error("cannot start " + program_ + ": " + std::strerror(e));
  }
  // Each set-up call's result counts: a failed one starts nothing (and every descriptor is closed).
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attr;
  bool actions_made = false, attr_made = false;
  int rc = posix_spawn_file_actions_init(&actions);
  actions_made = rc == 0;
  if (rc == 0) rc = posix_spawn_file_actions_adddup2(&actions, in[0], 0);
  if (rc == 0) rc = posix_spawn_file_actions_adddup2(&actions, err[1], 2);
  // Our programs ignore SIGPIPE and SIGXFSZ (run_main); the child gets the default back.
  if (rc == 0) {
    rc = posix_spawnattr_init(&attr);
    attr_made = rc == 0;
  }
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  sigaddset(&defaults, SIGXFSZ);
  if (rc == 0) rc = posix_spawnattr_setsigdefault(&attr, &defaults);
  if (rc == 0) rc = posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  if (rc == 0) rc = ::posix_spawnp(&pid_, args[0], &actions, &attr, args.data(), environ);
  if (actions_made) posix_spawn_file_actions_destroy(&actions);
  if (attr_made) posix_spawnattr_destroy(&attr);
  ::close(in[0]);
  ::close(err[1]);
  stdin_ = in[1];
  stderr_ = err[0];
  if (rc != 0) {
    pid_ = -1;
    close_fd(stdin_);
    close_fd(stderr_);
    throw std::runtime_error("cannot start " + program_ + ": " + std::strerror(rc));
  }
  try {
    start_reader();
  } catch (const std::exception& e) {  // no thread to read its stderr: the child is ended and reaped, not leaked
    finished_ = true;
    ::kill(pid_, SIGKILL);
    while (::waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {
    }
    close_fd(stdin_);
    close_fd(stderr_);
    throw std::runtime_error("cannot start " + program_ + ": no thread to read it: " + e.what());
  }
}

void ChildProcess::start_reader() {
  reader_ = std::thread([this] {
    char buf[4096];
    for (;;) {
      const ssize_t n = ::read(stderr_, buf, sizeof buf);
      if (n > 0) {
        err_.append(buf, static_cast<std::size_t>(n));
        if (err_.size() > 65536) err_.erase(0, err_.size() - 4096);  // only the end is ever shown
      } else if (n == 0 || errno != EINTR) {
        break;
      }
    }
  });
}

ChildProcess::~ChildProcess() {
  if (!finished_) finish();
}

bool ChildProcess::write(std::string_view bytes) {
  while (!bytes.empty() && stdin_ >= 0) {
    const ssize_t n = ::write(stdin_, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      close_fd(stdin_);  // EPIPE: the child stopped reading (SIGPIPE is ignored by our programs)
      return false;
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return stdin_ >= 0;
}

void ChildProcess::terminate() {
  if (finished_) return;
  finished_ = true;
  close_fd(stdin_);
  ::kill(pid_, SIGKILL);
  while (::waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {
  }
  if (reader_.joinable()) reader_.join();
  close_fd(stderr_);
}

std::string ChildProcess::finish() {
  if (finished_) return {};
  finished_ = true;
  close_fd(stdin_);
  int status = 0;
  pid_t r = -1;
  do {
    r = ::waitpid(pid_, &status, 0);
  } while (r < 0 && errno == EINTR);
  if (reader_.joinable()) reader_.join();
  close_fd(stderr_);
  if (r < 0) return program_ + ": cannot wait for it: " + std::strerror(errno);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {};
  const std::string said = last_line(err_);
  if (!said.empty()) return said;
  if (WIFSIGNALED(status)) return program_ + " was ended by signal " + std::to_string(WTERMSIG(status));
  return program_ + " exited with status " + std::to_string(WEXITSTATUS(status));
}

}  // namespace kf
