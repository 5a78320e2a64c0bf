// The small files a run publishes, on a disk that is full: the write fails
// with the cause named, and neither a partial file nor a temporary is left.
// A tiny tmpfs is the full disk: mounted here as root, and otherwise in a
// child process with a user and mount namespace of its own.
#include <gtest/gtest.h>
#include <sched.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "grainlog/log_format/format_error.h"
#include "grainlog/log_format/text_file.h"

namespace fs = std::filesystem;

namespace {

constexpr int kNoTmpfs = 99;  // the child's status when it could not mount one

bool mountTinyTmpfs(const fs::path& at) {
  return ::mount("tmpfs", at.c_str(), "tmpfs", 0, "size=64k") == 0;
}

// The child's own user and mount namespaces, its uid and gid mapped to
// root there (files it creates need both), its mounts private to it.
bool enterOwnNamespaces() {
  const uid_t uid = ::geteuid();
  const gid_t gid = ::getegid();
  if (::unshare(CLONE_NEWUSER | CLONE_NEWNS) != 0) return false;
  std::ofstream("/proc/self/uid_map") << "0 " << uid << " 1";
  std::ofstream("/proc/self/setgroups") << "deny";
  std::ofstream("/proc/self/gid_map") << "0 " << gid << " 1";
  return ::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) == 0;
}

// Runs `checks(folder)` with `folder` a full-to-be tmpfs of 64 kB; the
// checks' failures are reported as this test's.
template <typename Checks>
void onATinyTmpfs(Checks checks) {
  const fs::path folder = fs::temp_directory_path() / ("grainlog_full_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  if (::geteuid() == 0) {
    ASSERT_TRUE(mountTinyTmpfs(folder)) << "mount -t tmpfs at " << folder;
    checks(folder);
    ::umount(folder.c_str());
  } else {
    std::fflush(stdout);
    const pid_t pid = ::fork();
    if (pid == 0) {
      if (!enterOwnNamespaces() || !mountTinyTmpfs(folder)) ::_exit(kNoTmpfs);
      try {  // the child never returns into the test program
        checks(folder);
      } catch (const std::exception& e) {
        ADD_FAILURE() << e.what();
      }
      std::fflush(stdout);
      ::_exit(::testing::Test::HasFailure() ? 1 : 0);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) != kNoTmpfs)
        << "no tmpfs could be mounted in a user namespace (as unshare -rm does)";
    EXPECT_EQ(WEXITSTATUS(status), 0) << "the checks on the full disk failed (above)";
  }
  fs::remove_all(folder);
}

// Fills what is left of the filesystem.
void fill(const fs::path& folder) {
  std::ofstream filler(folder / "filler", std::ios::binary);
  const std::string block(4096, 'x');
  while (filler.write(block.data(), block.size())) {}
}

}  // namespace

TEST(FullDisk, ASmallFileIsWrittenWholeOrNotAtAll) {
  onATinyTmpfs([](const fs::path& folder) {
    const std::string path = (folder / "result.ini").string();
    grainlog::log::writeTextFile(path, "[result]\nstop_reason = first\n");
    fill(folder);
    const std::string big(16384, 'r');
    try {
      grainlog::log::writeTextFile(path, big);
      ADD_FAILURE() << "a write to a full disk succeeded";
    } catch (const grainlog::log::FormatError& e) {
      EXPECT_NE(std::string(e.what()).find("result.ini"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
    }
    std::ifstream in(path);
    const std::string kept((std::istreambuf_iterator<char>(in)), {});
    EXPECT_EQ(kept, "[result]\nstop_reason = first\n") << "the earlier file stays whole";
    for (const auto& e : fs::directory_iterator(folder))
      EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << "a temporary was left: " << e.path();
  });
}
