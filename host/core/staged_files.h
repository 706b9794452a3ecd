// staged_files.h — several output files that appear together or not at all.
//
// Each file is written under a temporary name beside its target; commit()
// renames them onto their targets in the order staged (stage the file that
// refers to the others last), and a StagedFiles destroyed before commit()
// removes its temporaries. Readers never see a half-written file, and a write
// that fails leaves nothing behind. (core/image_io.cpp does the same for one
// image.)
#pragma once

#include <filesystem>
#include <string_view>
#include <utility>
#include <vector>

namespace vkray {

class StagedFiles {
public:
  StagedFiles() = default;
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;
  /// Removes the temporaries of a StagedFiles that was never committed.
  ~StagedFiles();

  /// A fresh temporary path beside `target` (".NAME.tmp-PID-N.EXT"), to be
  /// written by the caller; creates `target`'s folder if it is missing.
  /// Throws RuntimeError when the folder cannot be created.
  std::filesystem::path stage(const std::filesystem::path& target);

  /// Stages `target` and writes `bytes` to its temporary, checking every
  /// write, the fsync and the close (core/file.h write_new_file); throws
  /// RuntimeError "cannot write 'TARGET': the OS's reason" after removing it.
  void write(const std::filesystem::path& target, std::string_view bytes);

  /// Renames every staged file onto its target. When a rename fails, the
  /// targets already renamed are removed again (and the temporaries by the
  /// destructor), and RuntimeError names the file.
  void commit();

  /// The targets, in the order staged.
  std::vector<std::filesystem::path> targets() const;

private:
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> files_; ///< temporary, target
  bool committed_ = false;
};

} // namespace vkray
