// SPDX-License-Identifier: GPL-3.0-or-later
// Reference strands in the real main window (issue 11 §4): File > Open Reference Strands draws
// them in their own layer, a bad file is a one-line error, and Fit Hairstyle to Reference
// replaces the document as one undo step and measures the distances. Needs an X display.
#include <vtkActor.h>
#include <vtkRenderer.h>
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <algorithm>
#include <memory>

#include "app/app_test.h"
#include "app/window_fixture.h"
#include "fit_dialog.h"
#include "hf/io/document_io.h"
#include "hf/widgets/hair_viewport.h"
#include "hf/widgets/layers_panel.h"
#include "main_window.h"
#include "pipeline_runner.h"
#include "reference_fit.h"
#include "reference_menu.h"

namespace {

constexpr int kRunTimeoutMs = 120000;
constexpr int kWisps = 30;
constexpr int kStrands = 10;
constexpr double kOneCentimetre = 0.01;

/// Writes `strands` to an OBJ of `l` records at `path`, each point mapped by `map` first.
template <typename Map>
bool writeObj(const QString& path, const hf::StrandSet& strands, Map map) {
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Text)) return false;
  for (const auto& point : strands.points) {
    const Eigen::Vector3d p = map(point);
    file.write(QStringLiteral("v %1 %2 %3\n").arg(p.x(), 0, 'f', 5).arg(p.y(), 0, 'f', 5).arg(p.z(), 0, 'f', 5).toLatin1());
  }
  for (std::size_t s = 0; s < strands.strandCount(); ++s) {
    QString line = QStringLiteral("l");
    for (std::uint32_t k = strands.offsets[s]; k < strands.offsets[s + 1]; ++k) line += QStringLiteral(" %1").arg(k + 1);
    file.write((line + '\n').toLatin1());
  }
  return true;
}

class ReferenceFitTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void init();
  void cleanup();

  void suggestedScaleFollowsTheExtent();
  void referenceIsDrawnInItsOwnLayerAndKeptAcrossResults();
  void badFileIsAOneLineErrorAndKeepsTheReference();
  void centimetreFileIsDrawnInMetres();
  void referenceBesideTheHeadIsFramedWithIt();
  void fitReplacesTheDocumentAsOneUndoStepAndMeasures();

 private:
  bool settle();
  /// Closes the message boxes the window opened (file errors).
  static int closeMessageBoxes();

  QTemporaryDir folder_;
  QString document_;
  QString exported_;
  std::unique_ptr<hf::app::MainWindow> window_;
  bool haveDisplay_ = false;
};

void ReferenceFitTest::initTestCase() {
  haveDisplay_ = hf::test::haveDisplay();
  QVERIFY(folder_.isValid());
  document_ = hf::test::writeSmallExample(folder_.path(), kWisps, kStrands);
  QVERIFY(!document_.isEmpty());
  exported_ = QDir(folder_.path()).filePath("reference.obj");
}

void ReferenceFitTest::init() {
  if (!haveDisplay_) return;
  window_ = std::make_unique<hf::app::MainWindow>();
  window_->resize(1400, 900);
  window_->show();
  QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  QVERIFY(window_->openDocument(document_));
  QVERIFY(settle());
  QVERIFY2(window_->lastResult() != nullptr, qPrintable(window_->lastError()));
  if (!QFile::exists(exported_)) QVERIFY(window_->exportStrands(exported_));
}

void ReferenceFitTest::cleanup() {
  closeMessageBoxes();
  window_.reset();
}

bool ReferenceFitTest::settle() { return hf::test::settleRunner(*window_, kRunTimeoutMs); }

int ReferenceFitTest::closeMessageBoxes() {
  int closed = 0;
  for (QWidget* widget : QApplication::topLevelWidgets()) {
    if (auto* box = qobject_cast<QMessageBox*>(widget); box && box->isVisible()) {
      box->close();
      ++closed;
    }
  }
  return closed;
}

void ReferenceFitTest::suggestedScaleFollowsTheExtent() {
  using hf::app::FitDialog;
  using hf::app::ReferenceFit;
  QCOMPARE(ReferenceFit::suggestedScale(0.4), 1.0);
  QCOMPARE(ReferenceFit::suggestedScale(40.0), 0.01);
  QCOMPARE(ReferenceFit::suggestedScale(400.0), 0.001);
  FitDialog dialog(7, 40.0, 0.01);
  QCOMPARE(dialog.options().guides, 7);  // at most one guide per strand
  QCOMPARE(dialog.options().scale, 0.01);
  auto* extent = dialog.findChild<QLabel*>("fit.extent");
  QVERIFY(extent != nullptr);
  QVERIFY2(extent->text().contains("40.0 cm"), qPrintable(extent->text()));
}

void ReferenceFitTest::referenceIsDrawnInItsOwnLayerAndKeptAcrossResults() {
  if (!haveDisplay_) QSKIP("no X display");
  auto& scene = window_->viewport()->scene();
  QVERIFY(scene.referenceActor() == nullptr);
  QVERIFY(!window_->findChild<QAction*>("action.fitReference")->isEnabled());
  QVERIFY(window_->referenceFit()->open(exported_));
  const std::size_t strands = window_->lastResult()->allStrands().strandCount();
  QVERIFY(scene.referenceStrands() != nullptr);
  QCOMPARE(scene.referenceStrands()->strandCount(), strands);
  QVERIFY(scene.referenceActor() != nullptr);
  QCOMPARE(scene.referenceActor()->GetVisibility(), 1);
  QVERIFY(window_->findChild<QAction*>("action.fitReference")->isEnabled());

  // The layers panel's box hides and shows it.
  auto* box = window_->layersPanel()->findChild<QCheckBox*>("layer.reference");
  QVERIFY(box != nullptr);
  QVERIFY(box->isChecked());
  box->click();
  QCOMPARE(scene.referenceActor()->GetVisibility(), 0);
  box->click();
  QCOMPARE(scene.referenceActor()->GetVisibility(), 1);

  // A new result (F5) keeps it; closing the reference removes it.
  window_->findChild<QAction*>("action.regenerate")->trigger();
  QVERIFY(settle());
  QVERIFY(scene.referenceActor() != nullptr);
  QCOMPARE(scene.referenceStrands()->strandCount(), strands);
  window_->findChild<QAction*>("action.closeReference")->trigger();
  QVERIFY(scene.referenceActor() == nullptr);
  QVERIFY(!window_->findChild<QAction*>("action.fitReference")->isEnabled());
}

void ReferenceFitTest::badFileIsAOneLineErrorAndKeepsTheReference() {
  if (!haveDisplay_) QSKIP("no X display");
  QVERIFY(window_->referenceFit()->open(exported_));
  const QString bad = QDir(folder_.path()).filePath("bad.obj");
  QFile file(bad);
  QVERIFY(file.open(QIODevice::WriteOnly));
  file.write("v 0 0 0\nv 1 1 1\nl 1 7\n");
  file.close();
  QVERIFY(!window_->referenceFit()->open(bad));
  QVERIFY2(window_->lastError().contains("bad.obj:3"), qPrintable(window_->lastError()));
  QVERIFY(!window_->lastError().contains('\n'));
  QCOMPARE(closeMessageBoxes(), 1);
  QVERIFY(!window_->referenceFit()->open(QDir(folder_.path()).filePath("missing.hair")));
  QVERIFY2(window_->lastError().contains("missing.hair"), qPrintable(window_->lastError()));
  QCOMPARE(closeMessageBoxes(), 1);
  // The reference read before is still the one drawn.
  QCOMPARE(window_->referenceFit()->path(), exported_);
  QVERIFY(window_->viewport()->scene().referenceActor() != nullptr);
}

void ReferenceFitTest::centimetreFileIsDrawnInMetres() {
  if (!haveDisplay_) QSKIP("no X display");
  // Our own strands, written in centimetres.
  const hf::StrandSet metres = window_->lastResult()->allStrands();
  const QString path = QDir(folder_.path()).filePath("centimetres.obj");
  QVERIFY(writeObj(path, metres, [](const Eigen::Vector3d& p) { return Eigen::Vector3d(100.0 * p); }));
  QVERIFY(window_->referenceFit()->open(path));
  QCOMPARE(window_->referenceFit()->scale(), 0.01);
  const auto drawn = window_->viewport()->scene().referenceStrands();
  QCOMPARE(drawn->strandCount(), metres.strandCount());
  QVERIFY((drawn->points.front() - metres.points.front()).norm() < 1e-5);
  window_->findChild<QAction*>("action.fitReference")->trigger();
  QVERIFY(window_->referenceMenu()->fitDialog() != nullptr);
  QCOMPARE(window_->referenceMenu()->fitDialog()->options().scale, 0.01);
  window_->referenceMenu()->fitDialog()->reject();
}

void ReferenceFitTest::referenceBesideTheHeadIsFramedWithIt() {
  if (!haveDisplay_) QSKIP("no X display");
  // Our strands moved 80 cm to the side: opening them frames them with the head, and so do the
  // view buttons afterwards.
  const hf::StrandSet metres = window_->lastResult()->allStrands();
  const QString path = QDir(folder_.path()).filePath("beside.obj");
  QVERIFY(writeObj(path, metres, [](const Eigen::Vector3d& p) { return Eigen::Vector3d(p + Eigen::Vector3d(0.8, 0.0, 0.0)); }));
  vtkRenderer* renderer = window_->viewport()->scene().renderer();
  const auto onScreen = [renderer](const Eigen::Vector3d& p) {
    renderer->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
    renderer->WorldToView();
    double view[3];
    renderer->GetViewPoint(view);
    return std::abs(view[0]) <= 1.0 && std::abs(view[1]) <= 1.0;
  };
  const auto everyPointShown = [&](const std::vector<Eigen::Vector3d>& points) {
    return std::all_of(points.begin(), points.end(), onScreen);
  };
  QVERIFY(!everyPointShown({metres.points.front() + Eigen::Vector3d(0.8, 0.0, 0.0)}));  // not before
  QVERIFY(window_->referenceFit()->open(path));
  const auto drawn = window_->viewport()->scene().referenceStrands();
  QVERIFY(everyPointShown(drawn->points));
  QVERIFY(everyPointShown(metres.points));
  for (const char* view : {"side", "back", "front"}) {
    window_->viewport()->setView(QString::fromLatin1(view));
    QVERIFY2(everyPointShown(drawn->points), view);
    QVERIFY2(everyPointShown(metres.points), view);
  }
}

void ReferenceFitTest::fitReplacesTheDocumentAsOneUndoStepAndMeasures() {
  if (!haveDisplay_) QSKIP("no X display");
  const hf::HairstyleDocument before = window_->document();
  QVERIFY(window_->referenceFit()->open(exported_));
  QSignalSpy measured(window_->referenceFit(), &hf::app::ReferenceFit::distancesMeasured);
  const int undoSteps = window_->undoStack()->count();

  window_->findChild<QAction*>("action.fitReference")->trigger();
  hf::app::FitDialog* dialog = window_->referenceMenu()->fitDialog();
  QVERIFY(dialog != nullptr);
  QCOMPARE(dialog->options().scale, 1.0);  // an .obj of our own metres
  dialog->setOptions(kWisps, 1.0);
  dialog->accept();
  QVERIFY(measured.wait(kRunTimeoutMs));

  // One undo step, the document's curves the guides, the distances on show.
  QCOMPARE(window_->undoStack()->count(), undoSteps + 1);
  QCOMPARE(window_->undoStack()->undoText(), QStringLiteral("Fit Hairstyle to Reference"));
  QCOMPARE(static_cast<int>(window_->document().curves.size()), kWisps);
  QCOMPARE(window_->document().wisps.count, kWisps);
  const auto d = *window_->referenceFit()->distances();
  QVERIFY2(d.inputToGrown.mean < kOneCentimetre, qPrintable(QString::number(d.inputToGrown.mean)));
  QVERIFY2(d.grownToInput.mean < kOneCentimetre, qPrintable(QString::number(d.grownToInput.mean)));
  QVERIFY(d.inputToGrown.p90 >= d.inputToGrown.mean * 0.5);
  QLabel* label = window_->referenceMenu()->fitLabel();
  QVERIFY(label->isVisible());
  QCOMPARE(label->text(), hf::app::ReferenceFit::describe(d));
  QVERIFY(label->text().contains("mm p90"));

  // Undo gives the document back.
  window_->undoStack()->undo();
  QVERIFY(settle());
  QCOMPARE(window_->document() == before, true);
}

}  // namespace

HF_APP_TEST(ReferenceFitTest);

#include "reference_fit_test.moc"
