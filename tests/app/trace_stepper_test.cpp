// SPDX-License-Identifier: GPL-3.0-or-later
// Stepping through one master's growth in the real main window (issue 11 §2): the Trace menu's
// keys move within [0, n - 1], the 3D node marker is the master's node i, the inspector's
// weights sum to 1, the projection and the stop reason show where they happen. Needs an X
// display.
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <memory>

#include "app/app_test.h"
#include "app/window_fixture.h"
#include "hf/io/document_io.h"
#include "hf/widgets/hair_viewport.h"
#include "hf/widgets/trace_inspector.h"
#include "hf/widgets/trace_view.h"
#include "main_window.h"
#include "pipeline_runner.h"
#include "trace_stepper.h"

namespace {

constexpr int kRunTimeoutMs = 120000;
constexpr int kWisps = 30;
constexpr int kStrands = 10;
constexpr double kWeightSumTolerance = 1e-9;

class TraceStepperTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void init();
  void cleanup();

  void keysStepWithinTheTrace();
  void shownNodeIsTheMastersNode();
  void inspectorWeightsSumToOne();
  void projectionAndStopShowWhereTheyHappen();
  void nothingSelectedIsRefusedInOneLine();
  void selectingAnotherWispTracesIt();
  void weightLabelsDoNotCoverEachOtherAlongAGridAxis();
  void traceDockGrowsToShowTheStep();

 private:
  bool settle();
  /// Selects `wisp` and presses `key` on the window.
  void selectAndPress(std::int32_t wisp, Qt::Key key);
  hf::app::TraceStepper& stepper() const { return *window_->traceStepper(); }
  /// Node `i` of wisp `wisp`'s master as grown.
  Eigen::Vector3d masterNode(std::int32_t wisp, std::size_t i) const;

  QTemporaryDir folder_;
  QString document_;
  std::unique_ptr<hf::app::MainWindow> window_;
  bool haveDisplay_ = false;
};

void TraceStepperTest::initTestCase() {
  haveDisplay_ = hf::test::haveDisplay();
  QVERIFY(folder_.isValid());
  document_ = hf::test::writeSmallExample(folder_.path(), kWisps, kStrands);
  QVERIFY(!document_.isEmpty());
}

void TraceStepperTest::init() {
  if (!haveDisplay_) QSKIP("no X display");
  window_ = std::make_unique<hf::app::MainWindow>();
  window_->resize(1400, 900);
  window_->show();
  QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  QApplication::setActiveWindow(window_.get());
  QVERIFY(window_->openDocument(document_));
  QVERIFY(settle());
  QVERIFY2(window_->lastResult() != nullptr, qPrintable(window_->lastError()));
}

void TraceStepperTest::cleanup() { window_.reset(); }

bool TraceStepperTest::settle() { return hf::test::settleRunner(*window_, kRunTimeoutMs); }

void TraceStepperTest::selectAndPress(std::int32_t wisp, Qt::Key key) {
  window_->viewport()->setSelection({wisp});
  QTest::keyClick(window_.get(), key);
}

Eigen::Vector3d TraceStepperTest::masterNode(std::int32_t wisp, std::size_t i) const {
  const hf::StrandSet& grown = *window_->lastResult()->grownMasters;
  for (std::size_t s = 0; s < grown.strandCount(); ++s) {
    if (grown.wisp[s] == wisp) return grown.begin(s)[i];
  }
  return Eigen::Vector3d::Constant(std::nan(""));
}

void TraceStepperTest::keysStepWithinTheTrace() {
  QVERIFY(!stepper().active());
  selectAndPress(3, Qt::Key_BracketRight);  // ] with no trace starts on the selection
  QVERIFY(stepper().active());
  QCOMPARE(stepper().wisp(), 3);
  QCOMPARE(stepper().step(), std::size_t{0});
  const std::size_t n = stepper().stepCount();
  QVERIFY(n > 3);
  QTest::keyClick(window_.get(), Qt::Key_BracketLeft);  // [ at 0 stays at 0
  QCOMPARE(stepper().step(), std::size_t{0});
  QTest::keyClick(window_.get(), Qt::Key_BracketRight);
  QTest::keyClick(window_.get(), Qt::Key_BracketRight);
  QCOMPARE(stepper().step(), std::size_t{2});
  QTest::keyClick(window_.get(), Qt::Key_BracketLeft);
  QCOMPARE(stepper().step(), std::size_t{1});
  window_->findChild<QAction*>("action.traceLast")->trigger();
  QCOMPARE(stepper().step(), n - 1);
  QTest::keyClick(window_.get(), Qt::Key_BracketRight);  // ] at n - 1 stays
  QCOMPARE(stepper().step(), n - 1);
  QCOMPARE(window_->traceInspector()->valueText("step"),
           QStringLiteral("%1 / %2 (%3 nodes)").arg(n - 1).arg(n - 1).arg(n));
  window_->findChild<QAction*>("action.traceFirst")->trigger();
  QCOMPARE(stepper().step(), std::size_t{0});
  // The inspector's buttons do the same.
  window_->traceInspector()->findChild<QWidget*>("trace.next")->setFocus();
  QTest::mouseClick(window_->traceInspector()->findChild<QWidget*>("trace.next"), Qt::LeftButton);
  QCOMPARE(stepper().step(), std::size_t{1});
  window_->findChild<QAction*>("action.traceStop")->trigger();
  QVERIFY(!stepper().active());
  QVERIFY(!stepper().view().active());
}

void TraceStepperTest::shownNodeIsTheMastersNode() {
  window_->viewport()->setSelection({5});
  window_->findChild<QAction*>("action.traceStart")->trigger();
  QVERIFY(stepper().active());
  const hf::StrandSet& grown = *window_->lastResult()->grownMasters;
  std::size_t strand = grown.strandCount();
  for (std::size_t s = 0; s < grown.strandCount(); ++s) {
    if (grown.wisp[s] == 5) strand = s;
  }
  QVERIFY(strand < grown.strandCount());
  QCOMPARE(stepper().stepCount(), grown.size(strand));
  for (std::size_t i = 0; i < stepper().stepCount(); ++i) {
    stepper().setStep(i);
    QCOMPARE(stepper().view().nodeMarker(), masterNode(5, i));
    QCOMPARE(stepper().trace()->steps[i].p, masterNode(5, i));
  }
}

void TraceStepperTest::inspectorWeightsSumToOne() {
  selectAndPress(7, Qt::Key_BracketRight);
  QVERIFY(stepper().active());
  const hf::widgets::TraceInspector& inspector = *window_->traceInspector();
  for (std::size_t i = 0; i < stepper().stepCount(); ++i) {
    stepper().setStep(i);
    const auto& step = stepper().trace()->steps[i];
    QCOMPARE(inspector.tableRows(), static_cast<int>(step.nodes.size()));
    if (step.nodes.empty()) continue;
    QVERIFY2(std::abs(inspector.tableWeightSum() - 1.0) < kWeightSumTolerance,
             qPrintable(QString::number(inspector.tableWeightSum(), 'g', 17)));
    QCOMPARE(stepper().view().gridMarkers(), static_cast<int>(step.nodes.size()));
  }
}

void TraceStepperTest::projectionAndStopShowWhereTheyHappen() {
  // The first master the collision rule projects somewhere: the arrows of the projection show
  // exactly at its projected steps, and the stop label only at the last step.
  std::int32_t projectedWisp = -1;
  for (std::int32_t wisp = 0; wisp < kWisps && projectedWisp < 0; ++wisp) {
    QVERIFY(stepper().traceWisp(wisp));
    for (const auto& step : stepper().trace()->steps) {
      if (step.projected) projectedWisp = wisp;
    }
  }
  QVERIFY2(projectedWisp >= 0, "no master of the example is projected by the collision rule");
  const auto& trace = *stepper().trace();
  for (std::size_t i = 0; i < trace.steps.size(); ++i) {
    stepper().setStep(i);
    QCOMPARE(stepper().view().projectionShown(), trace.steps[i].projected);
    QCOMPARE(stepper().view().stopShown(), i + 1 == trace.steps.size());
    const QString text = window_->traceInspector()->valueText("projected");
    QCOMPARE(text.startsWith("yes"), trace.steps[i].projected);
  }
  QVERIFY(window_->traceInspector()->valueText("stop").startsWith(
      QString::fromLatin1(hf::stopReasonName(trace.stop))));
}

void TraceStepperTest::nothingSelectedIsRefusedInOneLine() {
  window_->viewport()->setSelection({});
  QTest::keyClick(window_.get(), Qt::Key_BracketRight);
  QVERIFY(!stepper().active());
  QVERIFY2(window_->lastError().startsWith("Trace: pick a master first"),
           qPrintable(window_->lastError()));
}

void TraceStepperTest::selectingAnotherWispTracesIt() {
  selectAndPress(2, Qt::Key_BracketRight);
  QTest::keyClick(window_.get(), Qt::Key_BracketRight);
  QCOMPARE(stepper().wisp(), 2);
  window_->viewport()->setSelection({9});
  QCOMPARE(stepper().wisp(), 9);
  QCOMPARE(stepper().step(), std::size_t{0});
  // A new result (F5) keeps the wisp and the step.
  QTest::keyClick(window_.get(), Qt::Key_BracketRight);
  window_->findChild<QAction*>("action.regenerate")->trigger();
  QVERIFY(settle());
  QCOMPARE(stepper().wisp(), 9);
  QCOMPARE(stepper().step(), std::size_t{1});
  QCOMPARE(stepper().view().nodeMarker(), masterNode(9, 1));
}

void TraceStepperTest::weightLabelsDoNotCoverEachOtherAlongAGridAxis() {
  // Seen from the front (along the grid's z axis), each of the 8 corners of p's cell falls on
  // the same pixel as the corner behind it: their weight labels are stacked, not drawn over
  // each other, in every view and after the camera moves.
  selectAndPress(4, Qt::Key_BracketRight);
  QVERIFY(stepper().active());
  std::size_t eight = stepper().stepCount();
  for (std::size_t i = 0; i < stepper().stepCount() && eight == stepper().stepCount(); ++i) {
    if (stepper().trace()->steps[i].nodes.size() == 8) eight = i;
  }
  QVERIFY2(eight < stepper().stepCount(), "no step of the master reads all 8 corners");
  stepper().setStep(eight);  // zoomed in to a dozen cells around p, seen from the front
  window_->viewport()->renderNow();
  QCOMPARE(stepper().view().gridMarkers(), 8);
  QCOMPARE(stepper().view().overlappingLabels(), 0);
  for (const char* view : {"front", "side", "back"}) {  // the whole head: all 8 on a few pixels
    window_->viewport()->setView(QString::fromLatin1(view));
    window_->viewport()->renderNow();
    QCOMPARE(stepper().view().gridMarkers(), 8);
    QVERIFY2(stepper().view().stackedLabels() >= 4, view);  // at least one of each pair moved
    QVERIFY2(stepper().view().overlappingLabels() == 0, view);
  }
}

void TraceStepperTest::traceDockGrowsToShowTheStep() {
  // The Growth Trace panel opens as a tab under the parameters; a trace makes it tall enough
  // for the step's figures and its weights table (or 70 % of the window).
  auto* dock = window_->findChild<QDockWidget*>("traceDock");
  QVERIFY(dock != nullptr);
  const int before = dock->height();
  selectAndPress(6, Qt::Key_BracketRight);
  QVERIFY(stepper().active());
  QTest::qWait(50);
  QVERIFY(dock->isVisible());
  // Up to what the parameters above it leave (their own minimum height).
  QVERIFY2(dock->height() > before && dock->height() >= window_->height() * 4 / 10,
           qPrintable(QStringLiteral("%1 (was %2) of %3").arg(dock->height()).arg(before).arg(window_->height())));
  auto* table = window_->traceInspector()->findChild<QWidget*>("trace.weights");
  QVERIFY(table != nullptr);
  QVERIFY(table->height() >= 8 * 20);  // the 8 corners' rows without a scroll bar of its own
}

}  // namespace

HF_APP_TEST(TraceStepperTest);

#include "trace_stepper_test.moc"
