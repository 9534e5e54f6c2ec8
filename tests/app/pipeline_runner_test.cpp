// SPDX-License-Identifier: GPL-3.0-or-later
// The pipeline runner alone (no window, no display): jobs, queueing and cancelling.
#include <QDir>
#include <QSignalSpy>
#include <QTest>
#include <QThreadPool>
#include <filesystem>
#include <memory>

#include "app/app_test.h"
#include "hf/document/parameters.h"
#include "hf/io/document_io.h"
#include "pipeline_runner.h"

namespace {

constexpr int kRunTimeoutMs = 120000;

class PipelineRunnerTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void cancelFromAResultHandlerDropsTheQueuedJob();
  void submitFromAResultHandlerStartsIt();
  void adoptedSamplesServeTheNextJob();

 private:
  /// Submits `first`, lets its worker finish without delivering its result, then queues
  /// `second`: the runner hands over `first`'s result with `second` pending.
  void submitWithSecondQueued(hf::app::PipelineRunner& runner, const hf::HairstyleDocument& first,
                              const hf::HairstyleDocument& second) const;

  hf::HairstyleDocument document_;
  std::filesystem::path baseDir_;
};

void PipelineRunnerTest::initTestCase() {
  const QString path = QDir(QStringLiteral(HF_TEST_DATA_DIR)).filePath("styles/fig10_straight.json");
  auto read = hf::readDocument(path.toStdString());
  QVERIFY2(read.has_value(), read.has_value() ? "" : read.error().message.c_str());
  document_ = *read;
  document_.wisps.count = 12;
  document_.wisps.strands = 3;
  document_.grid.cell = 0.02;  // a coarse field: the runs are quick under the asan preset too
  baseDir_ = QFileInfo(path).absolutePath().toStdString();
}

void PipelineRunnerTest::submitWithSecondQueued(hf::app::PipelineRunner& runner,
                                                const hf::HairstyleDocument& first,
                                                const hf::HairstyleDocument& second) const {
  runner.submit(first, baseDir_);
  // The worker runs on the global pool; its result is delivered by the event loop, which does
  // not run until the test returns to it.
  QThreadPool::globalInstance()->waitForDone();
  runner.submit(second, baseDir_);
}

void PipelineRunnerTest::cancelFromAResultHandlerDropsTheQueuedJob() {
  // Issue 10: the runner moved the queued job out of an optional that the handler had emptied.
  hf::app::PipelineRunner runner;
  int results = 0;
  QObject::connect(&runner, &hf::app::PipelineRunner::resultReady, &runner,
                   [&](std::shared_ptr<const hf::PipelineResult> result,
                       const hf::HairstyleDocument&, double) {
                     QVERIFY(result != nullptr);
                     ++results;
                     runner.cancel();
                   });
  QSignalSpy started(&runner, &hf::app::PipelineRunner::started);
  QSignalSpy cancelled(&runner, &hf::app::PipelineRunner::cancelled);
  QSignalSpy failed(&runner, &hf::app::PipelineRunner::failed);
  QSignalSpy finished(&runner, &hf::app::PipelineRunner::finished);
  hf::HairstyleDocument second = document_;
  second.seed += 1;
  submitWithSecondQueued(runner, document_, second);
  QVERIFY(finished.wait(kRunTimeoutMs));
  QCOMPARE(results, 1);
  QCOMPARE(started.count(), 1);  // the cancelled queued document never ran
  QCOMPARE(cancelled.count(), 1);
  QCOMPARE(failed.count(), 0);
  QCOMPARE(finished.count(), 1);
  QCOMPARE(finished.front().front().toBool(), false);  // the newest document was not computed
  QVERIFY(!runner.busy());
}

void PipelineRunnerTest::submitFromAResultHandlerStartsIt() {
  hf::app::PipelineRunner runner;
  std::vector<std::uint64_t> seeds;
  hf::HairstyleDocument third = document_;
  third.seed += 2;
  QObject::connect(&runner, &hf::app::PipelineRunner::resultReady, &runner,
                   [&](std::shared_ptr<const hf::PipelineResult>,
                       const hf::HairstyleDocument& document, double) {
                     seeds.push_back(static_cast<std::uint64_t>(document.seed));
                     if (seeds.size() == 1) runner.submit(third, baseDir_);
                   });
  QSignalSpy finished(&runner, &hf::app::PipelineRunner::finished);
  hf::HairstyleDocument second = document_;
  second.seed += 1;
  submitWithSecondQueued(runner, document_, second);
  QVERIFY(finished.wait(kRunTimeoutMs));
  // The handler's document replaced the queued one: first, then third, never second.
  QCOMPARE(seeds.size(), std::size_t{2});
  QCOMPARE(seeds.back(), static_cast<std::uint64_t>(third.seed));
  QCOMPARE(finished.count(), 1);
  QCOMPARE(finished.front().front().toBool(), true);
  QVERIFY(!runner.busy());
}

void PipelineRunnerTest::adoptedSamplesServeTheNextJob() {
  // The A/B view's second run (the other field method) gets A's head and samples: it neither
  // reads nor samples the head again.
  hf::app::PipelineRunner a;
  QSignalSpy aResult(&a, &hf::app::PipelineRunner::resultReady);
  a.submit(document_, baseDir_);
  QVERIFY(aResult.wait(kRunTimeoutMs));
  const auto first = aResult.front().front().value<std::shared_ptr<const hf::PipelineResult>>();
  QVERIFY(first && first->head && first->samples);
  hf::HairstyleDocument other = document_;
  other.field.method = hf::FieldMethod::Laplace;
  hf::app::PipelineRunner b;
  QSignalSpy bResult(&b, &hf::app::PipelineRunner::resultReady);
  b.adoptHeadAndSamples(other.head, baseDir_, first->head, first->samples);
  b.submit(other, baseDir_);
  QVERIFY(bResult.wait(kRunTimeoutMs));
  const auto second = bResult.front().front().value<std::shared_ptr<const hf::PipelineResult>>();
  QVERIFY(second);
  QVERIFY(!second->recomputed[static_cast<std::size_t>(hf::Stage::Head)]);
  QVERIFY(!second->recomputed[static_cast<std::size_t>(hf::Stage::Samples)]);
  QCOMPARE(second->samples.get(), first->samples.get());
  QVERIFY(second->laplace.has_value());
}

}  // namespace

HF_APP_TEST(PipelineRunnerTest);

#include "pipeline_runner_test.moc"
