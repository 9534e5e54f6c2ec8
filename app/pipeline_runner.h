// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "hf/document/hairstyle_document.h"
#include "hf/pipeline.h"

namespace hf::app {

// === Runner

/// \brief Runs `hf::Pipeline::run` off the GUI thread, one job at a time, on one long-lived
/// `Pipeline` (so its stage cache carries over from run to run).
///
/// `submit` while a job runs cancels that job (through its `ProgressSink`) and queues the new
/// document; a later `submit` replaces the queued one, so only the newest document is ever
/// computed next. Results are handed back on the GUI thread (the worker's future is watched by a
/// `QFutureWatcher`, whose signal is queued to this object's thread). Every exception from core
/// is caught on the worker and becomes a `failed` message; none reaches the event loop.
class PipelineRunner : public QObject {
  Q_OBJECT

 public:
  /// \brief An idle runner with its own (empty) `Pipeline` cache.
  explicit PipelineRunner(QObject* parent = nullptr);
  /// \brief Cancels the running job and waits for it to end.
  ~PipelineRunner() override;

  /// \brief Regenerates `document`, whose relative paths are resolved in `baseDir`.
  void submit(const HairstyleDocument& document, const std::filesystem::path& baseDir);
  /// \brief Hands the next job a head already read with `loadHead(spec, baseDir)`, so that it
  /// is not read again (Pipeline::adoptHead); used when the GUI checks a mesh before it becomes
  /// the document's.
  void adoptHead(const HeadSpec& spec, const std::filesystem::path& baseDir,
                 std::shared_ptr<const HeadModel> head);
  /// \brief As adoptHead, with the samples another run built on `head` (Pipeline::adoptSamples),
  /// so that the head is not sampled again either: the A/B view's second run. Samples of
  /// another head are dropped.
  void adoptHeadAndSamples(const HeadSpec& spec, const std::filesystem::path& baseDir,
                           std::shared_ptr<const HeadModel> head, std::shared_ptr<const HeadSamples> samples);
  /// \brief Cancels the running job and drops the queued one. From a `resultReady` handler it
  /// drops the job queued behind that result: nothing more runs, `cancelled` and
  /// `finished(false)` follow.
  void cancel();

  /// \brief Whether a job is running (or queued).
  bool busy() const noexcept { return running_; }
  /// \brief Progress of the running stage in [0, 1] (reported by core's long stages).
  double progress() const noexcept;
  /// \brief Milliseconds the running job has taken so far (0 when idle).
  qint64 elapsedMilliseconds() const;

 signals:
  /// \brief A job started on the worker.
  void started();
  /// \brief A job produced `result` for `document` (possibly superseded by a queued one).
  void resultReady(std::shared_ptr<const hf::PipelineResult> result,
                   const hf::HairstyleDocument& document, double wallSeconds);
  /// \brief The newest job failed; `message` names the document key or file at fault.
  void failed(const QString& message);
  /// \brief The user cancelled the newest job.
  void cancelled();
  /// \brief The newest job ended (success, failure or cancel) and nothing is queued.
  void finished(bool succeeded);
  /// \brief `busy()` changed.
  void busyChanged(bool busy);

 private:
  /// A head read by the GUI, for the pipeline's head stage.
  struct AdoptedHead {
    HeadSpec spec;
    std::filesystem::path baseDir;
    std::shared_ptr<const HeadModel> head;
    std::shared_ptr<const HeadSamples> samples;  ///< of `head`, or null
  };
  struct Job {
    HairstyleDocument document;
    std::filesystem::path baseDir;
    std::optional<AdoptedHead> head;
  };
  struct Outcome {
    std::shared_ptr<const PipelineResult> result;
    std::optional<std::string> error;
    bool wasCancelled = false;
    HairstyleDocument document;
    double wallSeconds = 0.0;
  };
  class Sink;

  void start(Job job);
  void onJobDone();

  std::unique_ptr<Pipeline> pipeline_;
  std::shared_ptr<Sink> sink_;
  std::optional<Job> pending_;
  std::optional<AdoptedHead> adopted_;  ///< for the next job started
  QFutureWatcher<Outcome> watcher_;
  QElapsedTimer clock_;
  bool running_ = false;
  bool userCancelled_ = false;
};

}  // namespace hf::app

Q_DECLARE_METATYPE(std::shared_ptr<const hf::PipelineResult>)
Q_DECLARE_METATYPE(hf::HairstyleDocument)
