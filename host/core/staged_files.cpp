// staged_files.cpp — see staged_files.h.
#include "core/staged_files.h"

#include <string>
#include <system_error>

#include "core/error.h"
#include "core/file.h"

namespace vkray {

namespace fs = std::filesystem;

StagedFiles::~StagedFiles() {
  if (committed_) return;
  std::error_code ignored;
  for (const auto& [temporary, target] : files_) fs::remove(temporary, ignored);
}

fs::path StagedFiles::stage(const fs::path& target) {
  std::error_code ec;
  if (const fs::path parent = target.parent_path(); !parent.empty()) {
    fs::create_directories(parent, ec);
    if (ec)
      throw RuntimeError("cannot create directory '" + parent.string() + "': " + ec.message());
  }
  fs::path temporary = temporary_path_for(target);
  files_.emplace_back(temporary, target);
  return temporary;
}

void StagedFiles::write(const fs::path& target, std::string_view bytes) {
  write_new_file(stage(target), bytes, target);
}

void StagedFiles::commit() {
  for (std::size_t i = 0; i < files_.size(); ++i) {
    std::error_code ec;
    fs::rename(files_[i].first, files_[i].second, ec);
    if (ec) {
      // all or nothing: take back the files already renamed (the destructor
      // removes the temporaries left)
      std::error_code ignored;
      for (std::size_t j = 0; j < i; ++j) fs::remove(files_[j].second, ignored);
      throw RuntimeError("cannot rename a temporary file onto '" + files_[i].second.string() +
                         "': " + ec.message());
    }
  }
  committed_ = true;
}

std::vector<fs::path> StagedFiles::targets() const {
  std::vector<fs::path> targets;
  for (const auto& [temporary, target] : files_) targets.push_back(target);
  return targets;
}

} // namespace vkray
