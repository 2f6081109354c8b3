// Program outputs that appear all together or not at all (issue 9): each one is written to
// a temporary file beside its target, and commit() renames them into place. An output that
// is an input, or two outputs that are one file, are refused before anything is written.
#pragma once

#include <string>
#include <vector>

namespace featurelines {

/// True if the two paths name one file: the same canonical path, or (both existing) the
/// same device and inode, so hard links and symbolic links count as the same.
bool same_file(const std::string& a, const std::string& b);

class OutputFiles {
 public:
  /// `inputs`: the files that are read; no output may be one of them.
  explicit OutputFiles(std::vector<std::string> inputs = {});
  ~OutputFiles();  ///< removes the temporary files unless commit() ran
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;

  /// Registers an output file and creates its temporary file (empty) in the same folder;
  /// returns the temporary path to write to (a device or pipe such as /dev/null is
  /// returned as itself and written in place). `what` names the output in messages
  /// ("the lines (-o)").
  /// \throw IoError if the target is an input, another output, a directory, or its folder
  ///        does not exist or is not writable.
  std::string add(const std::string& target, const std::string& what);

  /// Renames every temporary file over its target (in the order added).
  /// \throw IoError if a rename fails (the outputs not yet renamed are removed).
  void commit();

 private:
  struct Entry {
    std::string given;      ///< the name the caller gave, for messages
    std::string target;     ///< where the output goes (symbolic links resolved)
    std::string temporary;  ///< where it is written first
    std::string what;
    bool in_place;  ///< a device or pipe (/dev/null): written directly, never renamed
  };
  std::vector<std::string> inputs_;
  std::vector<Entry> entries_;
  bool committed_ = false;
};

}  // namespace featurelines
