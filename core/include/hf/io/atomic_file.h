// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <string>

#include "hf/expected.h"

namespace hf {

// === Checks

/// \brief Checks, without writing, that `path` can be replaced by an atomic write: it names a
/// file, its folder exists and is writable, and it is absent or a writable regular file.
///
/// Refused with one line naming the path (`ErrorCode::WriteFailed`): a folder, a symbolic link,
/// a FIFO, a socket, a device, and a read-only file (no write bit for anyone, so even root's
/// writes respect a 0444 file). The same checks run again when the file is written.
Expected<void> checkWritableTarget(const std::filesystem::path& path);

// === Atomic writes

/// \brief How far an atomic write goes to survive a power loss (a crash of the process never
/// leaves a half-written target either way).
enum class Durability {
  Synced,  ///< the temporary and the folder are fsynced: for the user's own files (documents)
  Atomic,  ///< no fsync: for derived outputs that a rerun makes again (exports, caches), where
           ///< fsyncing a 24 MB OBJ took 0.5 s
};

/// \brief A file whose new contents are written to a temporary beside it (`<name>.tmp-PID-N`,
/// flushed and fsynced) and that replaces the target only when `commit()` renames it.
///
/// Until then the target is untouched. The destructor removes an uncommitted temporary, and
/// while it exists its path is registered so that `removeTemporariesOnSignals()` can unlink
/// it. Creating one first removes stale temporaries of the same target left by processes
/// that no longer run. Several `StagedFile`s let a caller write every output before
/// replacing any. Move-only.
class StagedFile {
 public:
  /// \brief Writes `bytes` to a fresh temporary beside `target`.
  /// \returns the staged file, or an error naming `target` (see `checkWritableTarget`).
  static Expected<StagedFile> create(const std::filesystem::path& target, const std::string& bytes,
                                     Durability durability = Durability::Synced);

  StagedFile(StagedFile&& other) noexcept;
  StagedFile& operator=(StagedFile&& other) noexcept;
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;
  ~StagedFile();

  /// \brief Renames the temporary over the target (atomic within the folder) and syncs the
  /// folder. \pre not committed yet.
  Expected<void> commit();

  const std::filesystem::path& target() const noexcept { return target_; }
  /// \brief The temporary's path (empty once committed).
  const std::filesystem::path& temporary() const noexcept { return temp_; }

 private:
  StagedFile(std::filesystem::path target, std::filesystem::path temp, int slot, Durability durability) noexcept;
  void discard() noexcept;

  std::filesystem::path target_;
  std::filesystem::path temp_;
  int slot_ = -1;  ///< signal-cleanup registry slot, -1 when not registered
  Durability durability_ = Durability::Synced;
};

/// \brief Writes `bytes` to `path` atomically: `StagedFile::create` then `commit()`.
/// A failure leaves the previous file as it was and no temporary behind.
Expected<void> writeFileAtomically(const std::filesystem::path& path, const std::string& bytes,
                                   Durability durability = Durability::Synced);

// === Interruption

/// \brief Installs handlers for SIGINT, SIGTERM and SIGHUP that unlink every registered
/// temporary (with async-signal-safe calls only), restore the default action and re-raise
/// the signal, so the process still dies of it. Signals the process ignores stay ignored.
///
/// A library does not take signals on its own: programs call this once (the `hairflow`
/// command line does). Calling it again does nothing. The registry of temporaries is the one
/// process-wide state of core, as signals are process-wide; it holds up to 64 temporaries at
/// a time (further ones are still removed on ordinary failures, only not on signals).
void removeTemporariesOnSignals();

}  // namespace hf
