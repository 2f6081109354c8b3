// Private to the library: the byte source every point-cloud reader reads from, and the
// checked conversion of one text token. A reader never trusts the file: every line is
// bounded, every token is checked, and every count a header declares is compared with the
// bytes that are left before anything is allocated for it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace featurelines::detail {

/// A regular file (or, for the fuzzers, a block of memory) read front to back through a
/// fixed window, as lines or as raw bytes. Errors are IoError sentences naming the file.
class Input {
 public:
  /// The longest line a reader accepts; point data lines are a few dozen bytes.
  static constexpr std::size_t kMaxLine = std::size_t(1) << 20;

  /// Opens a regular file. FIFOs, devices and directories are refused before anything is
  /// read from them (a FIFO would block, /dev/zero never ends).
  explicit Input(const std::string& path);
  /// Reads `size` bytes at `data` (not copied), reported under `name`.
  Input(std::string name, const char* data, std::size_t size);
  ~Input();
  Input(const Input&) = delete;
  Input& operator=(const Input&) = delete;

  const std::string& name() const { return name_; }
  /// Total size in bytes (of the file when it was opened).
  std::uint64_t size() const { return size_; }
  /// Bytes not yet consumed; what a declared count is checked against.
  std::uint64_t remaining() const { return consumed_ < size_ ? size_ - consumed_ : 0; }
  std::uint64_t position() const { return consumed_; }
  /// 1-based number of the line next_line() returned last.
  std::uint64_t line_number() const { return line_number_; }

  /// The next line without its "\n" (and "\r"); false at the end of the input.
  bool next_line(std::string_view& line);
  /// Copies up to n raw bytes; returns how many there were.
  std::size_t read(char* out, std::size_t n);
  /// Skips n raw bytes; false if the input ends first.
  bool skip(std::uint64_t n);

  /// Throws IoError "cannot read 'NAME': WHAT." (WHAT without the final full stop).
  [[noreturn]] void fail(const std::string& what) const;
  /// Throws IoError "cannot read 'NAME', line N: WHAT."
  [[noreturn]] void fail_line(const std::string& what) const;

 private:
  bool refill();  // more bytes into the window; false at the end
  /// One read(2) of at most n bytes into `out`, retried on EINTR; 0 at the end of the file
  /// (and at_end_ set). \throw IoError on a read error.
  std::size_t read_some(char* out, std::size_t n);

  std::string name_;
  int fd_ = -1;
  bool at_end_ = false;
  std::uint64_t size_ = 0;
  std::uint64_t consumed_ = 0;
  std::uint64_t line_number_ = 0;
  std::vector<char> storage_;
  const char* begin_ = nullptr;  // the unread bytes of the window
  const char* end_ = nullptr;
};

/// A token quoted for a message: at most 40 characters, unprintable bytes as '?'.
std::string quoted(std::string_view token);

/// The whitespace-separated words of a line (space, tab, \v, \f; "\r" is already gone).
void split_words(std::string_view line, std::vector<std::string_view>& words);

/// Why a token is not a usable coordinate; kNone when `value` holds it.
enum class NumberProblem { kNone, kNotANumber, kNotFinite, kOutOfRange };

/// Parses a whole token as a float (from_chars: independent of the C locale; a leading '+'
/// is allowed). Values that underflow become 0; NaN, infinities and values beyond the
/// float range are problems, as is anything left over ("1,5", "3x", "0x1p3").
NumberProblem parse_float(std::string_view token, float& value);

/// The message for a problem with `token`, e.g. "'nan' is not a finite number".
std::string number_message(NumberProblem problem, std::string_view token);

/// Parses a whole token as a non-negative integer; false for "-1", "abc", "1e3", overflow.
bool parse_count(std::string_view token, std::uint64_t& value);

/// True if `count` records of at least `min_bytes` each can fit in `available` bytes.
inline bool fits(std::uint64_t count, std::uint64_t min_bytes, std::uint64_t available) {
  return min_bytes == 0 ? true : count <= available / min_bytes;
}

}  // namespace featurelines::detail
