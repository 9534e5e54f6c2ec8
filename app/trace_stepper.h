// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QString>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "hf/pipeline.h"
#include "hf/strands/growth_trace.h"

namespace hf::widgets {
class HairViewport;
class TraceInspector;
class TraceView;
}  // namespace hf::widgets

namespace hf::app {

// === Stepping through one master's growth (issue 11 §2)

/// \brief The growth trace of one wisp's master on the result on screen (hf::traceWisp), the
/// step shown, and the two views of it: the 3D `TraceView` in the viewport's overlay (seen
/// through the hair, hidden by the head) and the `TraceInspector`'s numbers. The camera
/// follows the node shown (zoomed in to a dozen grid cells when a wisp's trace starts).
///
/// `traceWisp` starts on a wisp at step 0; `next`, `previous`, `first` and `last` move within
/// [0, n - 1]. A new result re-traces the same wisp (the step kept where it still exists), or
/// stops when the wisp is gone. Tracing is synchronous (one strand, about twice its growth).
/// No exception leaves it: errors are emitted as `error`.
class TraceStepper : public QObject {
  Q_OBJECT

 public:
  /// \brief Steps through masters of `viewport`'s result, shown in `inspector`.
  TraceStepper(widgets::HairViewport& viewport, widgets::TraceInspector& inspector,
               QObject* parent = nullptr);
  ~TraceStepper() override;

  /// \brief Traces wisp `wisp`'s master of the result on screen and shows step 0.
  /// \returns false, with `error` emitted, when nothing is shown or there is no such wisp.
  bool traceWisp(std::int32_t wisp);
  /// \brief Stops tracing: the 3D view and the inspector are emptied.
  void stop();
  /// \brief Removes the 3D view from the viewport's window for good (the window calls it while
  /// the viewport still renders); nothing is traced afterwards.
  void shutdown();
  /// \brief The next step (stays on the last).
  void next();
  /// \brief The previous step (stays on the first).
  void previous();
  /// \brief Step 0.
  void first();
  /// \brief Step n - 1, where the stop reason shows.
  void last();
  /// \brief Shows step `step`, clamped to [0, n - 1].
  void setStep(std::size_t step);
  /// \brief A new result is on screen: re-trace the wisp, or stop when it is gone.
  void resultShown();

  /// \brief Whether a trace is shown.
  bool active() const noexcept { return trace_ != nullptr; }
  /// \brief The traced wisp (-1 when none).
  std::int32_t wisp() const noexcept { return wisp_; }
  /// \brief The step shown.
  std::size_t step() const noexcept { return step_; }
  /// \brief n, the number of steps (nodes of the master), 0 when none.
  std::size_t stepCount() const noexcept { return trace_ ? trace_->steps.size() : 0; }
  /// \brief The trace shown, or null.
  std::shared_ptr<const GrowthTrace> trace() const { return trace_; }
  /// \brief Whether the ponytail stage moved this master after it grew (the trace is of the
  /// master as grown).
  bool gathered() const noexcept { return gathered_; }
  /// \brief The 3D view of the step.
  /// \pre `shutdown` has not been called.
  const widgets::TraceView& view() const { return *view_; }

 signals:
  /// \brief The step (or the trace) shown changed.
  void stepChanged(std::size_t step);
  /// \brief A trace started (`wisp`) or stopped (-1).
  void wispChanged(std::int32_t wisp);
  /// \brief Why a trace could not start (status bar).
  void error(const QString& message);
  /// \brief A passing message for the status bar.
  void status(const QString& message, int milliseconds);

 private:
  /// Traces `wisp` on the shown result and shows `step` (clamped); false when it cannot.
  bool retrace(std::int32_t wisp, std::size_t step, bool report);
  void show();

  widgets::HairViewport& viewport_;
  widgets::TraceInspector& inspector_;
  std::unique_ptr<widgets::TraceView> view_;
  std::shared_ptr<const PipelineResult> result_;  ///< the result traced
  std::shared_ptr<const GrowthTrace> trace_;
  std::int32_t wisp_ = -1;
  std::size_t step_ = 0;
  bool gathered_ = false;
  bool zoomNext_ = false;  ///< the next `show` zooms the camera in on the node
};

}  // namespace hf::app
