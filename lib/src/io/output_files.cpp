// Outputs written beside their targets and renamed into place: rename() within one folder
// is atomic, so a reader sees either the old file or the complete new one, never a part.
#include "featurelines/output_files.h"

#include "featurelines/errors.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace featurelines {
namespace fs = std::filesystem;

namespace {

std::string canonical_or_absolute(const std::string& path) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(fs::path(path), ec).lexically_normal();
  const fs::path p = fs::weakly_canonical(absolute, ec);
  return (ec ? absolute : p).string();
}

// The permissions a newly created file gets (0666 minus the umask); mkstemp makes 0600.
mode_t new_file_mode() {
  const mode_t mask = ::umask(022);
  ::umask(mask);
  return 0666 & ~mask;
}

}  // namespace

bool same_file(const std::string& a, const std::string& b) {
  if (canonical_or_absolute(a) == canonical_or_absolute(b)) return true;
  struct stat sa {}, sb {};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 &&
         sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

OutputFiles::OutputFiles(std::vector<std::string> inputs) : inputs_(std::move(inputs)) {}

OutputFiles::~OutputFiles() {
  if (committed_) return;
  for (const Entry& e : entries_)
    if (!e.in_place) std::remove(e.temporary.c_str());
}

std::string OutputFiles::add(const std::string& target, const std::string& what) {
  if (target.empty()) throw IoError(what + ": the file name is empty.");
  for (const std::string& input : inputs_)
    if (same_file(target, input))
      throw IoError(what + " '" + target + "' is the input file '" + input +
                    "': refusing to overwrite it.");
  for (const Entry& e : entries_)
    if (same_file(target, e.target))
      throw IoError(what + " '" + target + "' is the same file as " + e.what + " '" +
                    e.given + "'.");
  // Write beside the file a symbolic link points to, so the link itself stays.
  const fs::path resolved(canonical_or_absolute(target));
  std::error_code ec;
  if (fs::is_directory(resolved, ec))
    throw IoError(what + " '" + target + "' is a directory.");
  // A device or a pipe (/dev/null, a FIFO) is written in place: it cannot be replaced by
  // a rename, and there is nothing to leave behind.
  struct stat existing {};
  const bool exists = ::stat(resolved.c_str(), &existing) == 0;
  if (exists && !S_ISREG(existing.st_mode)) {
    entries_.push_back({target, resolved.string(), resolved.string(), what, true});
    return resolved.string();
  }
  const fs::path folder = resolved.parent_path();
  if (!fs::is_directory(folder, ec))
    throw IoError("cannot write " + what + " '" + target + "': the folder '" +
                  folder.string() + "' does not exist.");

  std::string pattern = (folder / ("." + resolved.filename().string() + ".XXXXXX")).string();
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0)
    throw IoError("cannot write " + what + " '" + target + "': " + std::strerror(errno) + ".");
  // A temporary file keeps the mode of the file it replaces, or gets a new file's mode.
  const mode_t mode = exists ? (existing.st_mode & 07777) : new_file_mode();
  ::fchmod(fd, mode);
  ::close(fd);
  entries_.push_back({target, resolved.string(), pattern, what, false});
  return pattern;
}

void OutputFiles::commit() {
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const Entry& e = entries_[i];
    if (e.in_place) continue;
    if (std::rename(e.temporary.c_str(), e.target.c_str()) != 0) {
      const std::string reason = std::strerror(errno);
      for (std::size_t j = i; j < entries_.size(); ++j)
        if (!entries_[j].in_place) std::remove(entries_[j].temporary.c_str());
      committed_ = true;
      throw IoError("cannot write " + e.what + " '" + e.given + "': " + reason + ".");
    }
  }
  committed_ = true;
}

}  // namespace featurelines
