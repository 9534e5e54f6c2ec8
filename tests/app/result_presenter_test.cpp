// SPDX-License-Identifier: GPL-3.0-or-later
// The presentation of a new result on the viewport and panels (the viewport needs an X
// display; without one the tests skip).
#include <QDir>
#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QTest>
#include <memory>

#include "app/app_test.h"
#include "commands.h"
#include "document_session.h"
#include "hf/io/document_io.h"
#include "hf/widgets/curves_panel.h"
#include "hf/widgets/edits_panel.h"
#include "hf/widgets/hair_viewport.h"
#include "hf/widgets/statistics_panel.h"
#include "hf/widgets/wisps_panel.h"
#include "result_presenter.h"

namespace {

constexpr int kWisps = 12;

class ResultPresenterTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void init();
  void cleanup();
  void resultReachesTheViewportAndEveryPanel();
  void curvesChangedSinceTheResultShowNoFit();
  void summaryCountsStrandsAndNodes();

 private:
  hf::app::ResultPresenter::Targets targets() const;

  std::shared_ptr<const hf::PipelineResult> result_;
  hf::HairstyleDocument document_;
  std::filesystem::path baseDir_;
  std::unique_ptr<hf::app::DocumentSession> session_;
  std::unique_ptr<hf::widgets::HairViewport> viewport_;
  std::unique_ptr<hf::widgets::CurvesPanel> curves_;
  std::unique_ptr<hf::widgets::EditsPanel> edits_;
  std::unique_ptr<hf::widgets::WispsPanel> wisps_;
  std::unique_ptr<hf::widgets::StatisticsPanel> statistics_;
  std::unique_ptr<QLabel> summary_;
};

void ResultPresenterTest::initTestCase() {
  const QString path =
      QDir(QStringLiteral(HF_TEST_DATA_DIR)).filePath("styles/fig10_straight.json");
  auto read = hf::readDocument(path.toStdString());
  QVERIFY(read.has_value());
  document_ = *read;
  document_.wisps.count = kWisps;
  document_.wisps.strands = 3;
  baseDir_ = QFileInfo(path).absolutePath().toStdString();
  hf::Pipeline pipeline;
  auto run = pipeline.run(document_, baseDir_);
  QVERIFY2(run.has_value(), run.has_value() ? "" : run.error().message.c_str());
  result_ = std::make_shared<const hf::PipelineResult>(std::move(*run));
}

void ResultPresenterTest::init() {
  if (!hf::test::haveDisplay()) QSKIP("no X display");
  session_ = std::make_unique<hf::app::DocumentSession>();
  session_->push(document_, "Document");
  viewport_ = std::make_unique<hf::widgets::HairViewport>();
  curves_ = std::make_unique<hf::widgets::CurvesPanel>();
  edits_ = std::make_unique<hf::widgets::EditsPanel>();
  wisps_ = std::make_unique<hf::widgets::WispsPanel>();
  statistics_ = std::make_unique<hf::widgets::StatisticsPanel>();
  summary_ = std::make_unique<QLabel>();
}

void ResultPresenterTest::cleanup() {
  summary_.reset();
  statistics_.reset();
  wisps_.reset();
  edits_.reset();
  curves_.reset();
  viewport_.reset();
  session_.reset();
}

hf::app::ResultPresenter::Targets ResultPresenterTest::targets() const {
  return {viewport_.get(), curves_.get(), edits_.get(), wisps_.get(), statistics_.get(),
          summary_.get()};
}

void ResultPresenterTest::resultReachesTheViewportAndEveryPanel() {
  hf::app::ResultPresenter presenter(*session_, targets());
  QVERIFY(presenter.shown().result == nullptr);
  presenter.present(result_, document_, 0.25);
  QCOMPARE(presenter.shown().result, result_);
  QCOMPARE(presenter.shown().document == document_, true);
  QCOMPARE(presenter.shown().fidelity.size(), document_.curves.size());
  QVERIFY(presenter.shown().headIsCurrent(document_));
  QCOMPARE(viewport_->result(), result_);
  QCOMPARE(curves_->curveCount(), static_cast<int>(document_.curves.size()));
  QCOMPARE(wisps_->wispCount(), kWisps);
  QCOMPARE(edits_->editCount(), 0);
  QCOMPARE(statistics_->valueText("strands"),
           QLocale().toString(static_cast<qulonglong>(result_->masters->strandCount() +
                                                      result_->members->strandCount())));
  QCOMPARE(summary_->text(), hf::app::ResultPresenter::summary(*result_, 0.25));
}

void ResultPresenterTest::curvesChangedSinceTheResultShowNoFit() {
  hf::app::ResultPresenter presenter(*session_, targets());
  presenter.refreshCurves();
  const QString unfitted = curves_->fitText(0);
  presenter.present(result_, document_, 0.25);
  QVERIFY(curves_->fitText(0) != unfitted);
  // Curve 0 deleted: the new curve 0 (the old curve 1) is not the result's curve 0.
  session_->push(hf::withCurveRemoved(document_, 0), "Delete");
  presenter.refreshCurves();
  QCOMPARE(curves_->curveCount(), static_cast<int>(document_.curves.size()) - 1);
  QCOMPARE(curves_->fitText(0), unfitted);
}

void ResultPresenterTest::summaryCountsStrandsAndNodes() {
  const QString text = hf::app::ResultPresenter::summary(*result_, 0.0424);
  const std::size_t strands = result_->masters->strandCount() + result_->members->strandCount();
  const std::size_t nodes = result_->masters->pointCount() + result_->members->pointCount();
  QCOMPARE(text, QStringLiteral("%1 strands · %2 nodes · 42 ms")
                     .arg(QLocale().toString(static_cast<qulonglong>(strands)),
                          QLocale().toString(static_cast<qulonglong>(nodes))));
}

}  // namespace

HF_APP_TEST(ResultPresenterTest);

#include "result_presenter_test.moc"
