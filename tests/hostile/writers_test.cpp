// writers_test.cpp — a full disk: every writer checks every write and the
// close, exits 1 with the OS's reason, removes its temporary and keeps the
// file that was there. Two ways to fill a disk: a 64 KiB tmpfs mounted here
// (root only; otherwise skipped with the reason printed) and RLIMIT_FSIZE,
// under which a write past the limit fails with EFBIG (any user).
#include <cerrno>
#include <cstring>

#include <sys/mount.h>

#include "hostile/hostile_fixture.h"

namespace vkray::hostile {
namespace {

/// A file that a failed write must leave as it was.
const std::string old_bytes = "the old file, which a failed write must keep\n";

class FullDisk : public Hostile {
protected:
  /// Writes `scene.json` and an old `out.EXT`, then renders to `out.EXT`
  /// (128 x 128, too big for the space left) and checks that vkray exits 1
  /// naming the file and `reason`, and that the folder holds what it held.
  void expect_clean_failure(const fs::path& folder, const std::string& ext, const Limits& limits,
                            const std::string& reason, bool fill = false) {
    write_file(folder / "scene.json", small_json_scene());
    const fs::path out = folder / ("out" + ext);
    write_file(out, old_bytes);
    if (fill) write_file(folder / "filler", std::string(128 * 1024, 'x')); // as much as fits
    const std::set<std::string> before = listing(folder);
    std::vector<std::string> args = render_args((folder / "scene.json").string(), out.string());
    args.insert(args.end(), {"--width", "128", "--height", "128"});
    const Outcome run = vkray(args, limits);
    EXPECT_EQ(run.signal, 0) << run.describe();
    EXPECT_EQ(run.status, 1) << run.describe();
    EXPECT_EQ(run.error_line(), "vkray: error: cannot write '" + out.string() + "': " + reason)
        << run.describe();
    EXPECT_EQ(run.err.find("wrote"), std::string::npos) << run.describe();
    EXPECT_EQ(read_all(out), old_bytes) << ext;
    EXPECT_EQ(listing(folder), before) << ext << ": a temporary file was left";
  }
};

TEST_F(FullDisk, FileSizeLimitFailsEveryImageFormatCleanly) {
  Limits limits;
  limits.file_size = 2048; // the 128 x 128 images are larger; stderr is smaller
  for (const std::string ext : {".png", ".jpg", ".exr", ".ppm"})
    expect_clean_failure(dir, ext, limits, "File too large");
}

TEST_F(FullDisk, FullTmpfsFailsEveryImageFormatCleanly) {
  if (::geteuid() != 0) GTEST_SKIP() << "not root: cannot mount a small tmpfs to fill";
  const fs::path mnt = dir / "mnt";
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=64k") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(errno);
  for (const std::string ext : {".png", ".jpg", ".exr", ".ppm"}) {
    fs::remove(mnt / "filler");
    expect_clean_failure(mnt, ext, Limits{}, "No space left on device", true);
  }
  ::umount(mnt.c_str());
}

TEST_F(FullDisk, ConvertLeavesNothingOnAFullDisk) {
  const fs::path scenes = fs::path(VKRAY_SOURCE_DIR) / "scenes";
  Limits limits;
  limits.file_size = 4096; // the meshes' PLY files are larger
  const Outcome run = vkray({"convert", (scenes / "meshes.json").string(), "-o", "out.json"}, limits);
  EXPECT_EQ(run.signal, 0) << run.describe();
  EXPECT_EQ(run.status, 1) << run.describe();
  EXPECT_TRUE(run.error_line().starts_with("vkray: error: cannot write '")) << run.describe();
  EXPECT_TRUE(run.error_line().ends_with("': File too large")) << run.describe();
  EXPECT_TRUE(listing(dir).empty()) << "convert left files behind";
}

} // namespace
} // namespace vkray::hostile
