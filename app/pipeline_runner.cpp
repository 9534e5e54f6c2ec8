// SPDX-License-Identifier: GPL-3.0-or-later
#include "pipeline_runner.h"

#include <QtConcurrent/QtConcurrentRun>
#include <atomic>
#include <chrono>
#include <new>
#include <utility>

#include "hf/exception.h"

namespace hf::app {

/// The job's progress sink: core's stages report a fraction and poll the cancel flag.
class PipelineRunner::Sink : public ProgressSink {
 public:
  void progress(double fraction) override { fraction_.store(fraction, std::memory_order_relaxed); }
  double fraction() const noexcept { return fraction_.load(std::memory_order_relaxed); }

 private:
  std::atomic<double> fraction_{0.0};
};

PipelineRunner::PipelineRunner(QObject* parent)
    : QObject(parent), pipeline_(std::make_unique<Pipeline>()) {
  qRegisterMetaType<std::shared_ptr<const hf::PipelineResult>>();
  qRegisterMetaType<hf::HairstyleDocument>();
  connect(&watcher_, &QFutureWatcher<Outcome>::finished, this, &PipelineRunner::onJobDone);
}

PipelineRunner::~PipelineRunner() {
  pending_.reset();
  if (sink_) sink_->cancel();
  watcher_.waitForFinished();
}

void PipelineRunner::submit(const HairstyleDocument& document,
                            const std::filesystem::path& baseDir) {
  Job job{document, baseDir, std::nullopt};
  if (running_) {
    pending_ = std::move(job);
    userCancelled_ = false;
    if (sink_) sink_->cancel();
    return;
  }
  start(std::move(job));
}

void PipelineRunner::adoptHead(const HeadSpec& spec, const std::filesystem::path& baseDir,
                               std::shared_ptr<const HeadModel> head) {
  adoptHeadAndSamples(spec, baseDir, std::move(head), nullptr);
}

void PipelineRunner::adoptHeadAndSamples(const HeadSpec& spec, const std::filesystem::path& baseDir,
                                         std::shared_ptr<const HeadModel> head,
                                         std::shared_ptr<const HeadSamples> samples) {
  if (samples && samples->headPtr() != head) samples.reset();  // samples of another head: never
  if (head) adopted_ = AdoptedHead{spec, baseDir, std::move(head), std::move(samples)};
}

void PipelineRunner::cancel() {
  if (!running_) return;
  pending_.reset();
  userCancelled_ = true;
  if (sink_) sink_->cancel();
}

double PipelineRunner::progress() const noexcept { return sink_ ? sink_->fraction() : 0.0; }

qint64 PipelineRunner::elapsedMilliseconds() const {
  return running_ && clock_.isValid() ? clock_.elapsed() : 0;
}

void PipelineRunner::start(Job job) {
  // The adopted head waits for the first job that uses it (opening a mesh first runs the new,
  // empty document).
  if (adopted_ && adopted_->spec == job.document.head) job.head = std::exchange(adopted_, std::nullopt);
  sink_ = std::make_shared<Sink>();
  userCancelled_ = false;
  const bool wasRunning = running_;
  running_ = true;
  clock_.start();
  Pipeline* pipeline = pipeline_.get();
  watcher_.setFuture(QtConcurrent::run([pipeline, sink = sink_, job = std::move(job)]() {
    Outcome out;
    out.document = job.document;
    const auto begin = std::chrono::steady_clock::now();
    // The one place (with the command executor) where core's exceptions are caught.
    try {
      if (job.head) {
        pipeline->adoptHead(job.head->spec, job.head->baseDir, job.head->head);
        if (job.head->samples) pipeline->adoptSamples(job.head->samples);
      }
      auto result = pipeline->run(job.document, job.baseDir, sink.get());
      if (result) {
        out.result = std::make_shared<const PipelineResult>(std::move(*result));
      } else {
        out.error = result.error().message;
      }
    } catch (const Cancelled&) {
      out.wasCancelled = true;
    } catch (const Exception& e) {
      out.error = e.what();
    } catch (const std::bad_alloc&) {
      out.error = "out of memory: lower wisps.count, wisps.strands or the grid resolution";
    } catch (const std::exception& e) {
      out.error = std::string("internal error: ") + e.what();
    }
    out.wallSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    return out;
  }));
  emit started();
  if (!wasRunning) emit busyChanged(true);
}

void PipelineRunner::onJobDone() {
  const Outcome out = watcher_.result();
  const bool superseded = pending_.has_value();
  // A superseded job's result is still newer than what is on screen; its failures are not
  // reported because the queued document may already fix them.
  if (out.result) emit resultReady(out.result, out.document, out.wallSeconds);
  // What is queued is decided after the handlers ran: one may have submitted a document (start
  // it rather than going idle) or cancelled the queued one (then there is nothing to start).
  if (pending_) {
    Job next = std::move(*pending_);
    pending_.reset();
    start(std::move(next));
    return;
  }
  running_ = false;
  sink_.reset();
  if (out.error && !superseded) emit failed(QString::fromStdString(*out.error));
  // A queued job the user cancelled from a resultReady handler counts as cancelled too.
  if ((out.wasCancelled || superseded) && userCancelled_) emit cancelled();
  userCancelled_ = false;
  emit busyChanged(false);
  emit finished(out.result != nullptr && !superseded);
}

}  // namespace hf::app
