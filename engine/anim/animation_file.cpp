#include "engine/anim/animation_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace kf {

std::string format_double(double value) {
  // "-0" would read back as the integer 0: keep negative zero's sign with a fraction.
  if (value == 0.0 && std::signbit(value)) return "-0.0";
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  (void)ec;  // 64 bytes always hold a shortest double
  return {buf, end};
}

AnimationFormat format_for_path(const std::string& path) {
  const std::string ext = ".txt";
  if (path.size() >= ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0) {
    return AnimationFormat::classic;
  }
  return AnimationFormat::json;
}

Animation parse_animation(std::string_view text, const std::string& path, const std::vector<std::string>& nodes) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) throw AnimationFileError(path + ":1: the file is empty");
  if (text[first] == '{' || text[first] == '[') return parse_json_animation(text, path, nodes);
  return parse_classic_animation(text, path, nodes);
}

Animation read_animation_file(const std::string& path, const std::vector<std::string>& nodes) {
  // Mapped, not copied: a large file is parsed straight from the page cache.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw AnimationFileError(path + ": cannot open: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    const int err = S_ISDIR(st.st_mode) ? EISDIR : errno;
    ::close(fd);
    throw AnimationFileError(path + ": cannot read: " + std::strerror(err));
  }
  const auto size = static_cast<std::size_t>(st.st_size);
  if (size == 0) {
    ::close(fd);
    return parse_animation(std::string_view(), path, nodes);
  }
  void* map = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
  const int map_err = errno;
  ::close(fd);
  if (map == MAP_FAILED) throw AnimationFileError(path + ": cannot read: " + std::strerror(map_err));
  struct Unmap {
    void* p;
    std::size_t n;
    ~Unmap() { ::munmap(p, n); }
  } unmap{map, size};
  return parse_animation(std::string_view(static_cast<const char*>(map), size), path, nodes);
}

namespace {

std::string format_json(const Animation& anim, const std::vector<std::string>& nodes) {
  std::string out = "{\"format\": \"keyframer-animation\", \"version\": 1,\n \"nodes\": [";
  for (std::size_t i = 0; i < nodes.size(); ++i) out += (i ? ", \"" : "\"") + nodes[i] + "\"";
  out += "],\n";
  if (anim.steps_per_segment) out += " \"steps_per_segment\": " + std::to_string(*anim.steps_per_segment) + ",\n";
  if (anim.interpolation != Interpolation::linear) {
    out += std::string(" \"interpolation\": \"") + interpolation_file_name(anim.interpolation) + "\",\n";
  }
  out += " \"keyframes\": [";
  for (std::size_t k = 0; k < anim.keyframes.size(); ++k) {
    out += k ? ",\n  {\"rbts\": [" : "\n  {\"rbts\": [";
    const Frame& frame = anim.keyframes[k];
    for (std::size_t i = 0; i < frame.size(); ++i) {
      const RigTForm& r = frame[i];
      out += i ? ",\n    " : "\n    ";
      out += "{\"t\": [" + format_double(r.t.x) + ", " + format_double(r.t.y) + ", " + format_double(r.t.z) +
             "], \"q\": [" + format_double(r.r.w) + ", " + format_double(r.r.x) + ", " + format_double(r.r.y) + ", " +
             format_double(r.r.z) + "]}";
    }
    out += "]}";
  }
  out += anim.keyframes.empty() ? "]}\n" : "\n ]}\n";
  return out;
}

std::string format_classic(const Animation& anim, const std::vector<std::string>& nodes) {
  std::string out = std::to_string(anim.keyframes.size()) + " " + std::to_string(nodes.size()) + "\n";
  for (const Frame& frame : anim.keyframes) {
    for (const RigTForm& r : frame) {
      out += format_double(r.t.x) + " " + format_double(r.t.y) + " " + format_double(r.t.z) + " " +
             format_double(r.r.w) + " " + format_double(r.r.x) + " " + format_double(r.r.y) + " " +
             format_double(r.r.z) + "\n";
    }
  }
  return out;
}

}  // namespace

std::string format_animation(const Animation& anim, const std::vector<std::string>& nodes, AnimationFormat format) {
  return format == AnimationFormat::classic ? format_classic(anim, nodes) : format_json(anim, nodes);
}

void write_animation_file(const std::string& path, const Animation& anim, const std::vector<std::string>& nodes,
                          const WriteOptions& options) {
  write_file_atomically(path, format_animation(anim, nodes, format_for_path(path)), options);
}

void write_file_atomically(const std::string& path, const std::string& contents, const WriteOptions& options) {
  std::string tmpl = path + ".tmp.XXXXXX";
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) throw AnimationFileError(path + ": cannot create a temporary file: " + std::strerror(errno));
  auto fail = [&](const std::string& what, int err) {
    ::close(fd);
    ::unlink(tmpl.c_str());
    throw AnimationFileError(path + ": " + what + ": " + std::strerror(err) + "; the old file is unchanged");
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
    throw AnimationFileError(path + ": cannot close: " + std::strerror(err) + "; the old file is unchanged");
  }
  if (::rename(tmpl.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmpl.c_str());
    throw AnimationFileError(path + ": cannot rename into place: " + std::strerror(err) +
                             "; the old file is unchanged");
  }
}

}  // namespace kf
