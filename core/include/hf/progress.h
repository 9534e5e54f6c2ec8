// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <atomic>

namespace hf {

/// \brief Where a long stage reports progress and learns it should stop.
///
/// `cancel()` may be called from any thread. Long stages read `cancelled()` once per strand or
/// solver layer; once it is true they stop early and throw `hf::Cancelled` themselves (the sink
/// never throws). The field solver also reports `progress()` once per layer.
class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  /// \brief Called with a fraction in [0, 1] of the current stage.
  virtual void progress(double /*fraction*/) {}
  void cancel() noexcept { cancelled_.store(true, std::memory_order_relaxed); }
  bool cancelled() const noexcept { return cancelled_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> cancelled_{false};
};

}  // namespace hf
