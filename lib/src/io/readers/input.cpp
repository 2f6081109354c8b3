// The bounded byte source of the readers, and checked token conversion.
#include "io/readers/input.h"

#include "featurelines/errors.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <system_error>

namespace featurelines::detail {
namespace {

// Twice the longest line: a line that does not fit in the window after compaction is too
// long; raw reads larger than the window bypass it.
constexpr std::size_t kWindow = 2 * Input::kMaxLine;

}  // namespace

Input::Input(const std::string& path) : name_(path) {
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer forever.
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    const int error = errno;
    throw IoError("cannot open '" + path + "' for reading (" + std::strerror(error) + ").");
  }
  struct stat info;
  if (::fstat(fd_, &info) != 0) {
    const int error = errno;
    ::close(fd_);
    throw IoError("cannot read '" + path + "' (" + std::strerror(error) + ").");
  }
  if (S_ISDIR(info.st_mode)) {
    ::close(fd_);
    throw IoError("cannot read '" + path + "': it is a directory, not a file.");
  }
  if (!S_ISREG(info.st_mode)) {
    ::close(fd_);
    throw IoError("cannot read '" + path +
                  "': it is not a regular file (a FIFO, a device or a socket), and only "
                  "regular files are read.");
  }
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags >= 0) ::fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK);
  size_ = static_cast<std::uint64_t>(info.st_size);
  storage_.resize(kWindow);
  begin_ = end_ = storage_.data();
}

Input::Input(std::string name, const char* data, std::size_t size)
    : name_(std::move(name)), at_end_(true), size_(size), begin_(data), end_(data + size) {}

Input::~Input() {
  if (fd_ >= 0) ::close(fd_);
}

void Input::fail(const std::string& what) const {
  throw IoError("cannot read '" + name_ + "': " + what + ".");
}

void Input::fail_line(const std::string& what) const {
  throw IoError("cannot read '" + name_ + "', line " + std::to_string(line_number_) + ": " +
                what + ".");
}

bool Input::refill() {
  if (at_end_) return false;
  // Keep the unread bytes, move them to the front, fill the rest.
  const std::size_t kept = static_cast<std::size_t>(end_ - begin_);
  if (kept > 0 && begin_ != storage_.data()) std::memmove(storage_.data(), begin_, kept);
  begin_ = storage_.data();
  end_ = begin_ + kept;
  const std::size_t room = storage_.size() - kept;
  if (room == 0) return false;
  const std::size_t got = read_some(storage_.data() + kept, room);
  end_ += got;
  return got > 0;
}

std::size_t Input::read_some(char* out, std::size_t n) {
  while (true) {
    const ssize_t got = ::read(fd_, out, n);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      const int error = errno;
      fail(std::string("a read failed (") + std::strerror(error) + ")");
    }
    if (got == 0) at_end_ = true;
    return static_cast<std::size_t>(got);
  }
}

bool Input::next_line(std::string_view& line) {
  std::size_t searched = 0;  // bytes of the window already known to hold no '\n'
  while (true) {
    const std::size_t available = static_cast<std::size_t>(end_ - begin_);
    const void* newline =
        available > searched ? std::memchr(begin_ + searched, '\n', available - searched)
                             : nullptr;
    if (newline != nullptr) {
      const char* nl = static_cast<const char*>(newline);
      std::size_t length = static_cast<std::size_t>(nl - begin_);
      ++line_number_;
      if (length > kMaxLine) fail_line("the line is longer than 1 MiB");
      line = std::string_view(begin_, length);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      consumed_ += length + 1;
      begin_ = nl + 1;
      return true;
    }
    searched = available;
    if (available > kMaxLine) {
      ++line_number_;
      fail_line("the line is longer than 1 MiB");
    }
    if (!refill()) {
      if (begin_ == end_) return false;
      // The last line has no "\n".
      ++line_number_;
      line = std::string_view(begin_, static_cast<std::size_t>(end_ - begin_));
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      consumed_ += static_cast<std::uint64_t>(end_ - begin_);
      begin_ = end_;
      return true;
    }
    searched = static_cast<std::size_t>(std::min<std::ptrdiff_t>(searched, end_ - begin_));
  }
}

std::size_t Input::read(char* out, std::size_t n) {
  std::size_t done = 0;
  while (done < n) {
    if (begin_ == end_) {
      if (at_end_) break;
      if (n - done >= storage_.size()) {  // a large block: straight into the caller's memory
        const std::size_t got = read_some(out + done, n - done);
        if (got == 0) break;
        done += got;
        consumed_ += got;
        continue;
      }
      if (!refill()) break;
    }
    const std::size_t take = std::min(n - done, static_cast<std::size_t>(end_ - begin_));
    std::memcpy(out + done, begin_, take);
    begin_ += take;
    done += take;
    consumed_ += take;
  }
  return done;
}

bool Input::skip(std::uint64_t n) {
  const std::uint64_t in_window = std::min<std::uint64_t>(n, static_cast<std::uint64_t>(end_ - begin_));
  begin_ += in_window;
  consumed_ += in_window;
  n -= in_window;
  if (n == 0) return true;
  if (at_end_) return false;
  if (consumed_ + n > size_) {  // past the end: consume what is there
    consumed_ = size_;
    at_end_ = true;
    return false;
  }
  if (::lseek(fd_, static_cast<off_t>(n), SEEK_CUR) < 0) {
    const int error = errno;
    fail(std::string("a seek failed (") + std::strerror(error) + ")");
  }
  consumed_ += n;
  return true;
}

std::string quoted(std::string_view token) {
  std::string out = "'";
  const std::size_t shown = std::min<std::size_t>(token.size(), 40);
  for (std::size_t i = 0; i < shown; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (token.size() > shown) out += "...";
  out += "'";
  return out;
}

void split_words(std::string_view line, std::vector<std::string_view>& words) {
  words.clear();
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; };
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && space(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !space(line[i])) ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
}

NumberProblem parse_float(std::string_view token, float& value) {
  const char* first = token.data();
  const char* last = first + token.size();
  if (first < last && *first == '+' && last - first > 1 && first[1] != '-' && first[1] != '+')
    ++first;  // from_chars does not take a leading '+'
  const auto r = std::from_chars(first, last, value);
  if (r.ptr != last || (r.ec != std::errc() && r.ec != std::errc::result_out_of_range) ||
      first == last)
    return NumberProblem::kNotANumber;
  if (r.ec == std::errc::result_out_of_range) {
    // Underflow (1e-50) is a zero; overflow (1e39) is not representable.
    double wide = 0;
    const auto w = std::from_chars(first, last, wide);
    if (w.ec == std::errc() && std::fabs(wide) < 1.0) {
      value = std::signbit(wide) ? -0.0f : 0.0f;
      return NumberProblem::kNone;
    }
    return NumberProblem::kOutOfRange;
  }
  if (!std::isfinite(value)) return NumberProblem::kNotFinite;
  return NumberProblem::kNone;
}

std::string number_message(NumberProblem problem, std::string_view token) {
  switch (problem) {
    case NumberProblem::kNotFinite:
      return quoted(token) + " is not a finite number";
    case NumberProblem::kOutOfRange:
      return quoted(token) + " is beyond the range of a float (3.4e38)";
    default:
      return "expected a number, found " + quoted(token);
  }
}

bool parse_count(std::string_view token, std::uint64_t& value) {
  const char* first = token.data();
  const char* last = first + token.size();
  if (first < last && *first == '+') ++first;
  const auto r = std::from_chars(first, last, value);
  return first != last && r.ec == std::errc() && r.ptr == last;
}

}  // namespace featurelines::detail
