// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/io/atomic_file.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include "support/temp_dir.h"

namespace hf {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& path) {
  std::ifstream stream(path, std::ios::binary);
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

std::vector<std::string> tempFiles(const fs::path& directory) {
  std::vector<std::string> out;
  for (const auto& entry : fs::directory_iterator(directory)) {
    const std::string name = entry.path().filename().string();
    if (name.find(".tmp-") != std::string::npos) out.push_back(name);
  }
  return out;
}

/// A pid that no process has (a child that has exited and been reaped).
pid_t deadPid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

class AtomicFile : public ::testing::Test {
 protected:
  const test::TempDir temp_;  // a fresh folder named after the test, removed afterwards
  const fs::path dir_ = temp_.path();
};

// === Staging

TEST_F(AtomicFile, StagedFileReplacesTheTargetOnlyOnCommit) {
  const fs::path path = dir_ / "out.vtp";
  std::ofstream(path) << "old";
  auto staged = StagedFile::create(path, "new");
  ASSERT_TRUE(staged.has_value()) << staged.error().message;
  EXPECT_EQ(readText(path), "old");
  ASSERT_EQ(tempFiles(dir_).size(), 1U);
  EXPECT_EQ(readText(staged->temporary()), "new");
  ASSERT_TRUE(staged->commit().has_value());
  EXPECT_EQ(readText(path), "new");
  EXPECT_TRUE(tempFiles(dir_).empty());
  EXPECT_FALSE(staged->commit().has_value());  // a second commit is refused, not a crash
}

TEST_F(AtomicFile, UncommittedStagedFileLeavesNothingBehind) {
  const fs::path path = dir_ / "out.vtp";
  std::ofstream(path) << "old";
  {
    auto staged = StagedFile::create(path, "new");
    ASSERT_TRUE(staged.has_value());
    StagedFile moved = std::move(*staged);
    EXPECT_EQ(tempFiles(dir_).size(), 1U);
  }
  EXPECT_EQ(readText(path), "old");
  EXPECT_TRUE(tempFiles(dir_).empty());
}

// The CLI's several --out: all staged first, so one refusal replaces none.
TEST_F(AtomicFile, AFailedStageLeavesEarlierTargetsAsTheyWere) {
  const fs::path first = dir_ / "a.vtp";
  const fs::path second = dir_ / "b.obj";
  std::ofstream(first) << "old a";
  fs::create_directories(second);
  {
    std::vector<StagedFile> staged;
    auto a = StagedFile::create(first, "new a");
    ASSERT_TRUE(a.has_value());
    staged.push_back(std::move(*a));
    const auto b = StagedFile::create(second, "new b");
    ASSERT_FALSE(b.has_value());
    EXPECT_EQ(b.error().message, second.string() + ": is a directory");
  }
  EXPECT_EQ(readText(first), "old a");
  EXPECT_TRUE(tempFiles(dir_).empty());
}

// === Targets that are refused

TEST_F(AtomicFile, RefusesASymbolicLinkAndKeepsWhatItPointsTo) {
  const fs::path real = dir_ / "real.json";
  const fs::path link = dir_ / "link.json";
  std::ofstream(real) << "real";
  fs::create_symlink(real, link);
  const auto result = writeFileAtomically(link, "new");
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().code, ErrorCode::WriteFailed);
  EXPECT_EQ(result.error().message, link.string() + ": is a symbolic link (not replaced)");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(readText(real), "real");
  EXPECT_TRUE(tempFiles(dir_).empty());
}

TEST_F(AtomicFile, RefusesAFifo) {
  const fs::path fifo = dir_ / "pipe.vtp";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto result = writeFileAtomically(fifo, "new");
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().message, fifo.string() + ": is a FIFO (not replaced)");
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_TRUE(tempFiles(dir_).empty());
}

// Only checked, never written: a bug here must not replace /dev/null when run as root.
TEST_F(AtomicFile, RefusesADevice) {
  const auto result = checkWritableTarget("/dev/null");
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().message, "/dev/null: is a device (not replaced)");
}

// The write bits decide, so root (which may write anything) respects a 0444 file too.
TEST_F(AtomicFile, RespectsAReadOnlyFile) {
  const fs::path path = dir_ / "frozen.obj";
  std::ofstream(path) << "old";
  fs::permissions(path, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  const auto result = writeFileAtomically(path, "new");
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().message, path.string() + ": is read-only (not replaced)");
  EXPECT_EQ(readText(path), "old");
  EXPECT_TRUE(tempFiles(dir_).empty());
}

TEST_F(AtomicFile, ChecksTheFolder) {
  const auto missing = checkWritableTarget(dir_ / "no" / "out.vtp");
  ASSERT_FALSE(missing.has_value());
  EXPECT_EQ(missing.error().message, (dir_ / "no" / "out.vtp").string() + ": folder " +
                                         (dir_ / "no").string() + " does not exist");
  const auto folder = checkWritableTarget(dir_);
  ASSERT_FALSE(folder.has_value());
  EXPECT_EQ(folder.error().message, dir_.string() + ": is a directory");
  EXPECT_TRUE(checkWritableTarget(dir_ / "new.vtp").has_value());
  EXPECT_FALSE(checkWritableTarget("").has_value());
}

TEST_F(AtomicFile, RefusesAFolderItCannotWriteTo) {
  fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec);
  if (::access(dir_.c_str(), W_OK) == 0) {
    GTEST_SKIP() << "running with permission to write into read-only folders (root)";
  }
  const auto readOnly = checkWritableTarget(dir_ / "new.vtp");
  ASSERT_FALSE(readOnly.has_value());
  EXPECT_EQ(readOnly.error().message,
            (dir_ / "new.vtp").string() + ": folder " + dir_.string() + " is not writable");
}

// === Stale temporaries

TEST_F(AtomicFile, RemovesStaleTemporariesOfTheSameTargetOnly) {
  const fs::path path = dir_ / "big.vtp";
  const std::string dead = std::to_string(deadPid());
  const std::string alive = std::to_string(::getppid());
  for (const std::string& name :
       {"big.vtp.tmp-" + dead + "-0", "big.vtp.tmp-" + dead + "-17", "big.vtp.tmp-" + alive + "-0",
        "big.vtp.tmp-" + dead + "-x", "big.vtpx.tmp-" + dead + "-0",
        "other.vtp.tmp-" + dead + "-0"}) {
    std::ofstream(dir_ / name) << "stale";
  }
  ASSERT_TRUE(writeFileAtomically(path, "new").has_value());
  EXPECT_EQ(readText(path), "new");
  std::vector<std::string> left = tempFiles(dir_);
  std::sort(left.begin(), left.end());
  // A running process's temporary may be in use; names that are not ours are not touched.
  // Sorted both sides: the order of the names depends on the two pids.
  std::vector<std::string> kept{"big.vtp.tmp-" + alive + "-0", "big.vtp.tmp-" + dead + "-x",
                                "big.vtpx.tmp-" + dead + "-0", "other.vtp.tmp-" + dead + "-0"};
  std::sort(kept.begin(), kept.end());
  EXPECT_EQ(left, kept);
}

// === Signals

// A child stages a file, tells the parent the temporary's name, and waits; the parent sends the
// signal. Deterministic: the signal arrives while the temporary exists and is registered.
void expectSignalRemovesTheTemporary(const fs::path& dir, int signalNumber) {
  const fs::path path = dir / "big.vtp";
  std::ofstream(path) << "old";
  int channel[2];
  ASSERT_EQ(::pipe(channel), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(channel[0]);
    ::alarm(60);                         // a broken handler fails the test instead of hanging it
    ::signal(signalNumber, SIG_DFL);     // a runner may start us with SIGINT ignored
    removeTemporariesOnSignals();
    auto staged = StagedFile::create(path, std::string(1 << 20, 'x'));
    if (!staged) ::_exit(3);
    const std::string temp = staged->temporary().string() + "\n";
    if (::write(channel[1], temp.data(), temp.size()) != static_cast<::ssize_t>(temp.size())) {
      ::_exit(4);
    }
    for (;;) ::pause();
  }
  ::close(channel[1]);
  std::string temp;
  char c = 0;
  while (::read(channel[0], &c, 1) == 1 && c != '\n') temp += c;
  ::close(channel[0]);
  ASSERT_FALSE(temp.empty());
  EXPECT_TRUE(fs::exists(temp)) << temp;
  ASSERT_EQ(::kill(child, signalNumber), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status)) << "exit status " << WEXITSTATUS(status);
  EXPECT_EQ(WTERMSIG(status), signalNumber);  // re-raised: the process still dies of it
  EXPECT_FALSE(fs::exists(temp)) << temp;
  EXPECT_EQ(readText(path), "old");
  EXPECT_TRUE(tempFiles(dir).empty());
}

TEST_F(AtomicFile, SigtermRemovesTheTemporaryAndKeepsTheOldFile) {
  expectSignalRemovesTheTemporary(dir_, SIGTERM);
}

TEST_F(AtomicFile, SigintRemovesTheTemporaryAndKeepsTheOldFile) {
  expectSignalRemovesTheTemporary(dir_, SIGINT);
}

}  // namespace
}  // namespace hf
