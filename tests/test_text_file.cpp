// The small files a run publishes, on a disk that is full: the write fails
// with the cause named, and neither a partial file nor a temporary is left.
// A tiny tmpfs is the full disk; it needs root (CI runs as root), and the
// test says so and skips elsewhere.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "grainlog/log_format/format_error.h"
#include "grainlog/log_format/text_file.h"

namespace fs = std::filesystem;

namespace {

class FullDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    mount_ = fs::temp_directory_path() / ("grainlog_full_" + std::to_string(::getpid()));
    fs::create_directories(mount_);
    if (::geteuid() != 0 || ::mount("tmpfs", mount_.c_str(), "tmpfs", 0, "size=64k") != 0) {
      fs::remove(mount_);
      GTEST_SKIP() << "a full disk needs a tmpfs mount, which needs root: skipped";
    }
    mounted_ = true;
  }
  void TearDown() override {
    if (mounted_) ::umount(mount_.c_str());
    fs::remove_all(mount_);
  }
  // Fills what is left of the filesystem.
  void fill() const {
    std::ofstream filler(mount_ / "filler", std::ios::binary);
    const std::string block(4096, 'x');
    while (filler.write(block.data(), block.size())) {}
  }
  fs::path mount_;
  bool mounted_ = false;
};

}  // namespace

TEST_F(FullDisk, ASmallFileIsWrittenWholeOrNotAtAll) {
  const std::string path = (mount_ / "result.ini").string();
  grainlog::log::writeTextFile(path, "[result]\nstop_reason = first\n");
  fill();
  const std::string big(16384, 'r');
  try {
    grainlog::log::writeTextFile(path, big);
    FAIL() << "a write to a full disk succeeded";
  } catch (const grainlog::log::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("result.ini"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
  }
  std::ifstream in(path);
  const std::string kept((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(kept, "[result]\nstop_reason = first\n") << "the earlier file stays whole";
  for (const auto& e : fs::directory_iterator(mount_))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << "a temporary was left: " << e.path();
}
