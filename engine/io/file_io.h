#pragma once
// Files and the messages about them: whole-file reads that no other program can crash, atomic writes that never
// lose the old file, and quoting a piece of input in a one-line message.
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace kf {

// One line: "PATH: what went wrong".
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The whole file, read (not mapped: a file that another program truncates while it is read gives a shorter
// text, never SIGBUS). Throws FileError for a missing, unreadable or non-regular file.
std::string read_file(const std::string& path);
// The same into `buffer`, which keeps at least `padding` bytes after the text (for a parser that reads past the
// end, as simdjson does) and is only grown, never shrunk: a buffer kept and reused costs no fresh pages. Returns
// the file's size; the text is buffer[0, size).
std::size_t read_file_into(const std::string& path, std::vector<char>& buffer, std::size_t padding);

struct WriteOptions {
  // Test hook: the write fails after this many bytes, as a full disk would.
  std::optional<std::size_t> fail_after_bytes;
};
// Atomic: a temporary file in the same folder, flushed, then renamed over `path`. Throws FileError; on failure
// (a full disk, a write limit, no permission) the old file is intact and no temporary is left.
void write_file_atomically(const std::string& path, std::string_view contents, const WriteOptions& options = {});

// A byte-order mark (UTF-8) at the start of a text is skipped: some editors save one.
std::string_view without_byte_order_mark(std::string_view text);

// `text` for a message, in single quotes and on one line (each run of blanks and control characters, line breaks
// included, shown as one space); past `max_chars` (about 80) it is cut and marked so: 'abc...' (cut, 10000000
// characters).
inline constexpr std::size_t kMaxQuotedChars = 80;
std::string quote_input(std::string_view text, std::size_t max_chars = kMaxQuotedChars);
// The same without quotes, for text that brings its own (a JSON value's dump).
std::string cut_for_message(std::string_view text, std::size_t max_chars = kMaxQuotedChars);

// A process that writes files ignores SIGXFSZ and SIGPIPE, so a write limit (ulimit -f) or a pipe whose reader
// went away fails the write (EFBIG, EPIPE) instead of ending the process; every program calls this at start
// (run_main).
void ignore_write_signals();

}  // namespace kf
