// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/io/atomic_file.h"

#include <array>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <optional>
#include <string_view>
#include <system_error>
#include <utility>

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>
#define HF_ATOMIC_FILE_POSIX 1
#endif

namespace hf {

namespace {

std::string systemMessage(int code) {
  return std::error_code(code, std::generic_category()).message();
}

Unexpected writeError(const std::filesystem::path& path, const std::string& reason) {
  return makeError(ErrorCode::WriteFailed, path.string() + ": " + reason);
}

std::filesystem::path folderOf(const std::filesystem::path& path) {
  return path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
}

// === Temporary names: "<target>.tmp-<pid>-<counter>"

constexpr std::string_view kTempMarker = ".tmp-";

/// Distinguishes the temp files of concurrent writes in one process; the pid separates processes.
std::atomic<unsigned> gTempCounter{0};

long currentPid() {
#ifdef HF_ATOMIC_FILE_POSIX
  return static_cast<long>(::getpid());
#else
  return 0;
#endif
}

std::filesystem::path tempPathFor(const std::filesystem::path& path) {
  std::filesystem::path temp = path;
  temp += std::string(kTempMarker) + std::to_string(currentPid()) + "-" +
          std::to_string(gTempCounter.fetch_add(1));
  return temp;
}

// === Signal-cleanup registry
//
// Fixed slots, so the handler touches no heap and no lock: a slot is claimed (Claimed) while
// its path is copied in, then published (Armed). The handler takes each Armed slot with a
// compare-exchange (Cleaning) before it reads the path, so a slot is never rewritten under it;
// a release that loses that race leaves the slot to the dying process.

enum SlotState : int { kFree = 0, kClaimed = 1, kArmed = 2, kCleaning = 3 };
constexpr std::size_t kSlotCount = 64;
constexpr std::size_t kSlotPathBytes = 4096;

struct Slot {
  std::atomic<int> state{kFree};
  std::array<char, kSlotPathBytes> path{};
};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

std::array<Slot, kSlotCount> gSlots;

int registerTemporary(const std::filesystem::path& temp) {
  const std::string& text = temp.native();
  if (text.size() + 1 > kSlotPathBytes) return -1;
  for (std::size_t i = 0; i < kSlotCount; ++i) {
    int expected = kFree;
    if (gSlots[i].state.compare_exchange_strong(expected, kClaimed, std::memory_order_acquire)) {
      std::memcpy(gSlots[i].path.data(), text.c_str(), text.size() + 1);
      gSlots[i].state.store(kArmed, std::memory_order_release);
      return static_cast<int>(i);
    }
  }
  return -1;
}

void unregisterTemporary(int slot) noexcept {
  if (slot < 0) return;
  int expected = kArmed;
  gSlots[static_cast<std::size_t>(slot)].state.compare_exchange_strong(
      expected, kFree, std::memory_order_acq_rel);
}

#ifdef HF_ATOMIC_FILE_POSIX
void removeTemporariesAndReraise(int signalNumber) {
  const int savedErrno = errno;
  for (Slot& slot : gSlots) {
    int expected = kArmed;
    if (slot.state.compare_exchange_strong(expected, kCleaning, std::memory_order_acquire)) {
      (void)::unlink(slot.path.data());
    }
  }
  // The signal is blocked while its handler runs: with the default action back, the raised
  // signal is delivered as the handler returns and ends the process with that signal.
  struct sigaction defaultAction {};
  defaultAction.sa_handler = SIG_DFL;
  sigemptyset(&defaultAction.sa_mask);
  (void)::sigaction(signalNumber, &defaultAction, nullptr);
  (void)::raise(signalNumber);
  errno = savedErrno;
}
#endif

// === Checks and writes

#ifdef HF_ATOMIC_FILE_POSIX
/// The pid in `name` when it is exactly `<targetName>.tmp-<pid>-<counter>`.
std::optional<long> tempOwner(std::string_view name, std::string_view targetName) {
  if (name.size() <= targetName.size() + kTempMarker.size() ||
      name.substr(0, targetName.size()) != targetName ||
      name.substr(targetName.size(), kTempMarker.size()) != kTempMarker) {
    return std::nullopt;
  }
  const std::string_view rest = name.substr(targetName.size() + kTempMarker.size());
  const auto dash = rest.find('-');
  if (dash == std::string_view::npos || dash == 0 || dash + 1 == rest.size()) return std::nullopt;
  auto allDigits = [](std::string_view text) {
    return text.find_first_not_of("0123456789") == std::string_view::npos;
  };
  if (!allDigits(rest.substr(0, dash)) || !allDigits(rest.substr(dash + 1))) return std::nullopt;
  long pid = 0;
  const auto parsed = std::from_chars(rest.data(), rest.data() + dash, pid);
  if (parsed.ec != std::errc{} || pid <= 0) return std::nullopt;
  return pid;
}

/// Why `path` (already lstat'ed into `info`) must not be replaced, or an empty string.
std::string targetProblem(const std::filesystem::path& path, const struct stat& info) {
  const mode_t type = info.st_mode & S_IFMT;
  if (type == S_IFDIR) return "is a directory";
  if (type == S_IFLNK) return "is a symbolic link (not replaced)";
  if (type == S_IFIFO) return "is a FIFO (not replaced)";
  if (type == S_IFSOCK) return "is a socket (not replaced)";
  if (type == S_IFCHR || type == S_IFBLK) return "is a device (not replaced)";
  if (type != S_IFREG) return "is not a regular file (not replaced)";
  if ((info.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0) return "is read-only (not replaced)";
  if (::access(path.c_str(), W_OK) != 0) return "is not writable: " + systemMessage(errno);
  return {};
}

/// Removes `<target>.tmp-PID-N` files of processes that no longer run.
void removeStaleTemporaries(const std::filesystem::path& target) {
  const std::string targetName = target.filename().string();
  std::error_code ec;
  std::filesystem::directory_iterator it(folderOf(target), ec);
  if (ec) return;
  const long self = currentPid();
  for (; it != std::filesystem::directory_iterator(); it.increment(ec)) {
    if (ec) return;
    const std::string name = it->path().filename().string();
    const auto owner = tempOwner(name, targetName);
    if (!owner || *owner == self) continue;
    // EPERM means the process exists under another user: its temporary may be in use.
    if (::kill(static_cast<pid_t>(*owner), 0) == 0 || errno != ESRCH) continue;
    struct stat info {};
    if (::lstat(it->path().c_str(), &info) == 0 && S_ISREG(info.st_mode)) {
      (void)::unlink(it->path().c_str());
    }
  }
}

/// Writes `bytes` to a new file `temp` (which must not exist) and fsyncs it.
/// Returns an empty string on success, else the reason.
std::string writeTempFile(const std::filesystem::path& temp, const std::filesystem::path& target,
                          const std::string& bytes, bool sync, bool& created) {
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) return "cannot create a temporary file beside it: " + systemMessage(errno);
  created = true;
  std::string reason;
  // An existing file keeps its permissions across the replacement.
  struct stat info {};
  if (::stat(target.c_str(), &info) == 0) {
    (void)::fchmod(fd, info.st_mode & 07777);
  }
  std::size_t written = 0;
  while (reason.empty() && written < bytes.size()) {
    const ::ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno != EINTR) reason = "write failed: " + systemMessage(errno);
    } else {
      written += static_cast<std::size_t>(n);
    }
  }
  if (reason.empty() && sync && ::fsync(fd) != 0) reason = "fsync failed: " + systemMessage(errno);
  if (::close(fd) != 0 && reason.empty()) reason = "close failed: " + systemMessage(errno);
  return reason;
}

/// Makes the rename itself durable; failure here loses nothing, so it is not reported.
void syncDirectory(const std::filesystem::path& directory) {
  const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  (void)::close(fd);
}
#else
void removeStaleTemporaries(const std::filesystem::path&) {}

std::string writeTempFile(const std::filesystem::path& temp, const std::filesystem::path&,
                          const std::string& bytes, bool, bool& created) {
  if (std::filesystem::exists(temp)) return "temporary file already exists";
  std::ofstream stream(temp, std::ios::binary | std::ios::trunc);
  if (!stream) return "cannot create a temporary file beside it";
  created = true;
  stream.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  stream.flush();
  if (!stream) return "write failed";
  stream.close();
  if (!stream) return "close failed";
  return {};
}

void syncDirectory(const std::filesystem::path&) {}
#endif

}  // namespace

Expected<void> checkWritableTarget(const std::filesystem::path& path) {
  if (path.empty() || !path.has_filename()) return writeError(path, "not a file name");
  const std::filesystem::path directory = folderOf(path);
#ifdef HF_ATOMIC_FILE_POSIX
  struct stat info {};
  if (::lstat(path.c_str(), &info) == 0) {
    if (const std::string problem = targetProblem(path, info); !problem.empty()) {
      return writeError(path, problem);
    }
  } else if (errno != ENOENT) {
    return writeError(path, "cannot inspect: " + systemMessage(errno));
  }
  struct stat folder {};
  if (::stat(directory.c_str(), &folder) != 0 || !S_ISDIR(folder.st_mode)) {
    return writeError(path, "folder " + directory.string() + " does not exist");
  }
  if (::access(directory.c_str(), W_OK | X_OK) != 0) {
    return writeError(path, "folder " + directory.string() + " is not writable");
  }
#else
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return writeError(path, "is a directory");
  if (!std::filesystem::is_directory(directory, ec)) {
    return writeError(path, "folder " + directory.string() + " does not exist");
  }
#endif
  return {};
}

Expected<StagedFile> StagedFile::create(const std::filesystem::path& target, const std::string& bytes,
                                        Durability durability) {
  if (auto ok = checkWritableTarget(target); !ok) return Unexpected{ok.error()};
  removeStaleTemporaries(target);
  std::filesystem::path temp = tempPathFor(target);
  // Registered before it exists: a signal in between finds nothing to unlink, which is fine.
  const int slot = registerTemporary(temp);
  bool created = false;
  const std::string reason = writeTempFile(temp, target, bytes, durability == Durability::Synced, created);
  if (!reason.empty()) {
    std::error_code ec;
    if (created) std::filesystem::remove(temp, ec);
    unregisterTemporary(slot);
    return writeError(target, reason);
  }
  return StagedFile(target, std::move(temp), slot, durability);
}

StagedFile::StagedFile(std::filesystem::path target, std::filesystem::path temp, int slot,
                       Durability durability) noexcept
    : target_(std::move(target)), temp_(std::move(temp)), slot_(slot), durability_(durability) {}

StagedFile::StagedFile(StagedFile&& other) noexcept
    : target_(std::move(other.target_)),
      temp_(std::exchange(other.temp_, {})),
      slot_(std::exchange(other.slot_, -1)),
      durability_(other.durability_) {}

StagedFile& StagedFile::operator=(StagedFile&& other) noexcept {
  if (this != &other) {
    discard();
    target_ = std::move(other.target_);
    temp_ = std::exchange(other.temp_, {});
    slot_ = std::exchange(other.slot_, -1);
    durability_ = other.durability_;
  }
  return *this;
}

StagedFile::~StagedFile() { discard(); }

void StagedFile::discard() noexcept {
  if (!temp_.empty()) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
    temp_.clear();
  }
  unregisterTemporary(std::exchange(slot_, -1));
}

Expected<void> StagedFile::commit() {
  if (temp_.empty()) return writeError(target_, "already written");
  std::error_code ec;
  std::filesystem::rename(temp_, target_, ec);
  if (ec) {
    discard();
    return writeError(target_, "cannot replace the file: " + ec.message());
  }
  temp_.clear();
  unregisterTemporary(std::exchange(slot_, -1));
  if (durability_ == Durability::Synced) syncDirectory(folderOf(target_));
  return {};
}

Expected<void> writeFileAtomically(const std::filesystem::path& path, const std::string& bytes,
                                   Durability durability) {
  auto staged = StagedFile::create(path, bytes, durability);
  if (!staged) return Unexpected{staged.error()};
  return staged->commit();
}

void removeTemporariesOnSignals() {
#ifdef HF_ATOMIC_FILE_POSIX
  static std::atomic<bool> installed{false};
  if (installed.exchange(true)) return;
  for (const int signalNumber : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction previous {};
    if (::sigaction(signalNumber, nullptr, &previous) != 0) continue;
    if (previous.sa_handler == SIG_IGN) continue;  // nohup and friends: keep ignoring
    struct sigaction action {};
    action.sa_handler = &removeTemporariesAndReraise;
    sigemptyset(&action.sa_mask);
    action.sa_flags = 0;
    (void)::sigaction(signalNumber, &action, nullptr);
  }
#endif
}

}  // namespace hf
