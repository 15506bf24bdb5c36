#include "engine/io/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>

namespace kf {

namespace {

// The whole file into `buffer` (a std::string or std::vector<char>), followed by `padding` more bytes that belong
// to the buffer; returns the file's size. The buffer only grows, so one kept and reused is filled only once.
template <typename Buffer>
std::size_t read_into(const std::string& path, Buffer& buffer, std::size_t padding) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw FileError(path + ": cannot open: " + std::strerror(errno));
  struct Close {
    int fd;
    ~Close() { ::close(fd); }
  } close_fd{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw FileError(path + ": cannot read: " + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) {
    throw FileError(path + ": cannot read: " + std::strerror(S_ISDIR(st.st_mode) ? EISDIR : EINVAL));
  }
  // Sized from fstat, then read to the end: a file that shrinks meanwhile gives fewer bytes, one that grows is
  // read as far as it had grown.
  const std::size_t want = static_cast<std::size_t>(st.st_size) + 1 + padding;
  if (buffer.size() < want) buffer.resize(want);
  std::size_t done = 0;
  for (;;) {
    if (done + padding == buffer.size()) buffer.resize(buffer.size() * 2);
    const ssize_t n = ::read(fd, buffer.data() + done, buffer.size() - padding - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw FileError(path + ": cannot read: " + std::strerror(errno));
    }
    if (n == 0) break;
    done += static_cast<std::size_t>(n);
  }
  return done;
}

}  // namespace

std::string read_file(const std::string& path) {
  std::string text;
  text.resize(read_into(path, text, 0));
  return text;
}

std::size_t read_file_into(const std::string& path, std::vector<char>& buffer, std::size_t padding) {
  return read_into(path, buffer, padding);
}

void write_file_atomically(const std::string& path, std::string_view contents, const WriteOptions& options) {
  std::string tmpl = path + ".tmp.XXXXXX";
  const int fd = ::mkostemp(tmpl.data(), O_CLOEXEC);  // not inherited by a child (ffmpeg) started meanwhile
  if (fd < 0) throw FileError(path + ": cannot create a temporary file: " + std::strerror(errno));
  auto fail = [&](const std::string& what, int err) {
    ::close(fd);
    ::unlink(tmpl.c_str());
    throw FileError(path + ": " + what + ": " + std::strerror(err) + "; the old file is unchanged");
  };
  std::size_t to_write = contents.size();
  if (options.fail_after_bytes && *options.fail_after_bytes < to_write) to_write = *options.fail_after_bytes;
  std::size_t done = 0;
  while (done < to_write) {
    const ssize_t n = ::write(fd, contents.data() + done, to_write - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("cannot write", errno);
    }
    done += static_cast<std::size_t>(n);
  }
  if (done < contents.size()) fail("cannot write", ENOSPC);
  if (::fsync(fd) != 0) fail("cannot flush", errno);
  if (::fchmod(fd, 0644) != 0) fail("cannot set permissions", errno);
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmpl.c_str());
    throw FileError(path + ": cannot close: " + std::strerror(err) + "; the old file is unchanged");
  }
  if (::rename(tmpl.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmpl.c_str());
    throw FileError(path + ": cannot rename into place: " + std::strerror(err) + "; the old file is unchanged");
  }
}

std::string_view without_byte_order_mark(std::string_view text) {
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  if (text.substr(0, kBom.size()) == kBom) text.remove_prefix(kBom.size());
  return text;
}

namespace {

// The first `max_chars` of `text` on one line: each run of spaces, tabs, line breaks and other control characters
// becomes one space, so that a quoted input never breaks the message's single line.
std::string one_line(std::string_view text, std::size_t max_chars) {
  std::string out;
  const std::string_view head = text.substr(0, max_chars);
  out.reserve(head.size());
  for (const char c : head) {
    const auto u = static_cast<unsigned char>(c);
    const bool blank = u < 0x20 || u == 0x7f || c == ' ';
    if (!blank) {
      out += c;
    } else if (out.empty() || out.back() != ' ') {
      out += ' ';
    }
  }
  return out;
}

}  // namespace

std::string cut_for_message(std::string_view text, std::size_t max_chars) {
  std::string out = one_line(text, max_chars);
  if (text.size() > max_chars) out.append("... (cut, ").append(std::to_string(text.size())).append(" characters)");
  return out;
}

std::string quote_input(std::string_view text, std::size_t max_chars) {
  std::string out = "'";
  out.append(one_line(text, max_chars));
  if (text.size() <= max_chars) return out.append("'");
  return out.append("...' (cut, ").append(std::to_string(text.size())).append(" characters)");
}

void ignore_write_signals() {
  std::signal(SIGXFSZ, SIG_IGN);
  std::signal(SIGPIPE, SIG_IGN);
}

}  // namespace kf
