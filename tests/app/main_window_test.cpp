// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end tests of the real main window: they sketch in the viewport with mouse events, click
// the panels, undo and redo, save and open, and wait for the pipeline runner's results. They need
// an X display (ctest runs them under xvfb-run) and skip without one.

// Before QtTest: route QTest's widget mouse events through QWindow, so mouse moves carry the
// buttons held since QTest::mousePress, as real ones do.
#define QTEST_QPA_MOUSE_HANDLING

#include "app/app_test.h"
#include "support/scalp_pixel.h"
#include "main_window.h"
#include "hf/geometry/mannequin.h"
#include "hf/io/mesh_io.h"
#include "hf/io/report.h"
#include "hf/widgets/edits_panel.h"
#include "hf/widgets/wisps_panel.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QHeaderView>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStatusBar>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <QTreeWidget>
#include <QTimer>
#include <QUndoStack>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <vector>
#include <numbers>

#include "hf/constraints/curve_geometry.h"
#include "hf/io/document_io.h"
#include "hf/widgets/curves_panel.h"
#include "hf/io/report.h"
#include "hf/widgets/edits_panel.h"
#include "hf/widgets/hair_viewport.h"
#include "hf/widgets/layers_panel.h"
#include "hf/widgets/parameters_panel.h"
#include "hf/widgets/statistics_panel.h"
#include "hf/widgets/virtual_display.h"
#include "pipeline_runner.h"

namespace {

using hf::widgets::Tool;

constexpr int kRunTimeoutMs = 120000;  // a cold run loads the head and its grid samples
constexpr double kVectorTolerance = 1e-12;
constexpr int kWisps = 30;
constexpr int kStrands = 10;

QString dataFile(const char* relative) {
  return QDir(QStringLiteral(HF_TEST_DATA_DIR)).filePath(relative);
}

std::vector<QPoint> line(QPoint start, QPoint step, int count) {
  std::vector<QPoint> points;
  for (int i = 0; i < count; ++i) points.push_back(start + i * step);
  return points;
}

/// Whether strand `i` has the same nodes in `a` and `b`.
bool sameStrand(const hf::StrandSet& a, const hf::StrandSet& b, std::size_t i) {
  return a.size(i) == b.size(i) &&
         std::equal(a.begin(i), a.begin(i) + static_cast<std::ptrdiff_t>(a.size(i)), b.begin(i));
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void init();
  void cleanup();

  void opensTheDocumentAndGenerates();
  void startsOnTheExampleHairstyle();
  void straightStrokeAddsACurveAndRegenerates();
  void ponytailCircleThenTailAddsACurve();
  void curlStrokeAddsACurveWithFittedWaves();
  void strokeOffTheScalpIsRefusedWithCoresReason();
  void strokeOfAFewPixelsIsRefusedAndNothingChanges();
  void ponytailCircleOnTheFaceIsRefusedAtOnce();
  void refusedTailKeepsTheCircle();
  void headThatFailsToLoadLeavesTheDocumentUntouched();
  void openedHeadIsReadOnce();
  void undoAndRedoRegenerate();
  void deletingACurveFromThePanelIsUndoable();
  void parameterEditsAreMergedUndoableCommands();
  void ctrlZInAParameterFieldUndoesTheDocument();
  void failedRunKeepsTheLastResultAndNamesTheKey();
  void layerTogglesReachTheSceneAndFieldLayers();
  void saveThenOpenRoundTrips();
  void probeReportsTheFieldAtAGridNode();
  void pickShowsTheStrandInTheInspector();
  void exportsStrandsFieldAndScreenshot();
  void runnerComputesOnlyTheNewestDocument();
  void aboutBoxShowsTheLicenceAndHeadAttributions();
  void closingWithUnsavedChangesAsksFirst();

  void editToolsAreOnTheToolBar();
  void cutStrokeShortensThePickedMaster();
  void dragMovesTheGrabbedNode();
  void curlEditStrokeCurlsTheSelection();
  void regenerateStrokeRegrowsTheSelection();
  void cutThatCrossesNothingIsReportedAndNotKept();
  void wispsListSelectsAndFollowsTheView();
  void editsPanelEnableAndRemoveUpdateTheHair();

 private:
  /// Clicks column `column` of the row shown at position `row` of the tree named `name`.
  void clickRow(const char* name, int row, int column, Qt::KeyboardModifiers modifiers = {});
  /// Waits until the runner is idle; false on timeout.
  bool settle(QSignalSpy& finished);
  /// Presses at the first point, moves through the rest and releases at the last.
  void drag(const std::vector<QPoint>& points);
  /// A pixel whose eye ray meets the scalp, nearest the projection of `target` (head space).
  std::optional<QPoint> scalpPixel(const Eigen::Vector3d& target) const;
  std::optional<QPoint> scalpPixel() const;
  /// The pixel nearest the scalp centroid's projection around which a ring of half-axes `rx`
  /// and `ry` (2 px to spare) lies wholly on the scalp: a ponytail circle the check accepts
  /// wherever the docks leave the viewport (scalpPixel alone can sit near the hairline).
  std::optional<QPoint> scalpRingCentre(int rx, int ry) const;
  /// The pixel, on a 4-pixel lattice, whose eye ray meets the face (head, not scalp) at the
  /// point nearest the eye: the tip of the nose seen from the front.
  std::optional<QPoint> nosePixel() const;
  /// A closed ring of 25 points around `centre`, half-axes `rx` and `ry` pixels.
  static std::vector<QPoint> ring(QPoint centre, int rx, int ry);
  /// Draws `strokes` with `tool` and waits for the run; true when a run finished.
  bool sketch(Tool tool, const std::vector<std::vector<QPoint>>& strokes);
  QPoint pixelOf(const Eigen::Vector3d& p) const;
  /// Waits until the runner is idle and stays idle once queued events ran (an edit that does
  /// not apply is undone from the event loop, which starts another run).
  bool settleAll(QSignalSpy& finished);
  /// A master (= wisp) of at least 10 nodes whose middle is in the view, nearest the eye, with
  /// its middle segment running more up-down than sideways on screen.
  std::optional<std::size_t> editableMaster() const;
  /// Selects the wisp of the master under its middle pixel with a real Pick click (members
  /// hidden); returns the selected wisp.
  std::optional<std::int32_t> pickWisp();
  /// Presses `key` and draws `strokes`; true when runs finished and the runner is idle.
  bool drawEdit(Qt::Key key, Tool tool, const std::vector<std::vector<QPoint>>& strokes);
  /// Master `wisp`'s nodes in the last result.
  std::vector<Eigen::Vector3d> masterNodes(std::size_t wisp) const;
  /// Saves the screen to $HF_APP_TEST_SHOTS/<name>.png when that folder is set (for looking at
  /// the window; no test depends on it).
  void shoot(const QString& name) const;

  QTemporaryDir folder_;
  QString smallDocument_;
  std::unique_ptr<hf::app::MainWindow> window_;
  bool haveDisplay_ = false;
};

void MainWindowTest::initTestCase() {
  haveDisplay_ = hf::test::haveDisplay();
  if (!haveDisplay_) QSKIP("no X display");
  qRegisterMetaType<hf::FieldProbe>();
  qRegisterMetaType<hf::widgets::StrandReport>();
  QVERIFY(folder_.isValid());
  // A small copy of the Fig. 10 example: its nine straight strokes, few wisps.
  auto example = hf::readDocument(dataFile("styles/fig10_straight.json").toStdString());
  QVERIFY2(example.has_value(), example.has_value() ? "" : example.error().message.c_str());
  example->wisps.count = kWisps;
  example->wisps.strands = kStrands;
  smallDocument_ = QDir(folder_.path()).filePath("small.json");
  QVERIFY(hf::writeDocument(*example, smallDocument_.toStdString()).has_value());
}

void MainWindowTest::init() {
  if (!haveDisplay_) QSKIP("no X display");
  window_ = std::make_unique<hf::app::MainWindow>();
  window_->resize(1400, 900);
  window_->show();
  QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  QApplication::setActiveWindow(window_.get());
  QSignalSpy finished(window_->runner(), &hf::app::PipelineRunner::finished);
  QVERIFY(window_->openDocument(smallDocument_));
  QVERIFY(settle(finished));
  QVERIFY2(window_->lastResult() != nullptr, qPrintable(window_->lastError()));
}

void MainWindowTest::cleanup() { window_.reset(); }

bool MainWindowTest::settle(QSignalSpy& finished) {
  QElapsedTimer clock;
  clock.start();
  while (window_ ? window_->runner()->busy() : false) {
    const int left = kRunTimeoutMs - static_cast<int>(clock.elapsed());
    if (left <= 0 || !finished.wait(left)) return !window_->runner()->busy();
  }
  QCoreApplication::processEvents();
  return true;
}

void MainWindowTest::drag(const std::vector<QPoint>& points) {
  hf::widgets::HairViewport* viewport = window_->viewport();
  QTest::mousePress(viewport, Qt::LeftButton, Qt::NoModifier, points.front());
  for (std::size_t i = 1; i < points.size(); ++i) QTest::mouseMove(viewport, points[i]);
  QTest::mouseRelease(viewport, Qt::LeftButton, Qt::NoModifier, points.back());
}

std::optional<QPoint> MainWindowTest::scalpPixel(const Eigen::Vector3d& target) const {
  const auto px = hf::test::scalpPixelNear(*window_->lastResult()->head, window_->viewport()->camera(), target);
  if (!px) return std::nullopt;
  return QPoint(px->x(), px->y());
}

std::optional<QPoint> MainWindowTest::scalpPixel() const {
  return scalpPixel(window_->lastResult()->head->scalpCentroid());
}

std::optional<QPoint> MainWindowTest::nosePixel() const {
  const hf::HeadModel& head = *window_->lastResult()->head;
  const hf::Camera camera = window_->viewport()->camera();
  std::optional<QPoint> best;
  double nearest = std::numeric_limits<double>::infinity();
  for (int y = 20; y < camera.height - 20; y += 4) {
    for (int x = 20; x < camera.width - 20; x += 4) {
      const auto [origin, direction] = hf::pixelRay(camera, Eigen::Vector2d(x, y));
      const auto hit = head.headRayHit(origin, direction);
      if (!hit || head.scalpRayHit(origin, direction)) continue;
      if (hit->t < nearest) {
        nearest = hit->t;
        best = QPoint(x, y);
      }
    }
  }
  return best;
}

std::optional<QPoint> MainWindowTest::scalpRingCentre(int rx, int ry) const {
  const hf::HeadModel& head = *window_->lastResult()->head;
  const hf::Camera camera = window_->viewport()->camera();
  const Eigen::Vector2d aim = hf::projectToPixel(camera, head.scalpCentroid());
  std::vector<QPoint> candidates;
  for (int y = 8; y < camera.height - 8; y += 2) {
    for (int x = 8; x < camera.width - 8; x += 2) {
      if ((Eigen::Vector2d(x, y) - aim).norm() < 150.0) candidates.emplace_back(x, y);
    }
  }
  std::sort(candidates.begin(), candidates.end(), [&](QPoint a, QPoint b) {
    return (Eigen::Vector2d(a.x(), a.y()) - aim).squaredNorm() < (Eigen::Vector2d(b.x(), b.y()) - aim).squaredNorm();
  });
  auto onScalp = [&](QPoint p) {
    const auto [origin, direction] = hf::pixelRay(camera, Eigen::Vector2d(p.x(), p.y()));
    return head.scalpRayHit(origin, direction).has_value();
  };
  for (const QPoint& c : candidates) {
    if (!onScalp(c)) continue;
    const auto points = ring(c, rx + 2, ry + 2);
    if (std::all_of(points.begin(), points.end(), onScalp)) return c;
  }
  return std::nullopt;
}

std::vector<QPoint> MainWindowTest::ring(QPoint centre, int rx, int ry) {
  std::vector<QPoint> points;
  for (int i = 0; i <= 24; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 24.0;
    points.push_back(centre + QPoint(static_cast<int>(std::lround(rx * std::cos(a))),
                                     static_cast<int>(std::lround(ry * std::sin(a)))));
  }
  return points;
}

bool MainWindowTest::sketch(Tool tool, const std::vector<std::vector<QPoint>>& strokes) {
  // The tool's key, as a user would press it.
  const Qt::Key key = tool == Tool::Straight   ? Qt::Key_S
                      : tool == Tool::Ponytail ? Qt::Key_T
                                               : Qt::Key_C;
  QTest::keyClick(window_->viewport(), key);
  if (window_->viewport()->tool() != tool) return false;
  QSignalSpy finished(window_->runner(), &hf::app::PipelineRunner::finished);
  for (const auto& stroke : strokes) drag(stroke);
  if (!settle(finished)) return false;
  return !finished.isEmpty();
}

QPoint MainWindowTest::pixelOf(const Eigen::Vector3d& p) const {
  const Eigen::Vector2d px = hf::projectToPixel(window_->viewport()->camera(), p);
  return QPoint(static_cast<int>(std::lround(px.x())), static_cast<int>(std::lround(px.y())));
}

bool MainWindowTest::settleAll(QSignalSpy& finished) {
  for (int round = 0; round < 10; ++round) {
    if (!settle(finished)) return false;
    QTest::qWait(20);
    if (!window_->runner()->busy()) return true;
  }
  return false;
}

std::vector<Eigen::Vector3d> MainWindowTest::masterNodes(std::size_t wisp) const {
  const hf::StrandSet& masters = *window_->lastResult()->masters;
  const auto* first = &masters.begin(wisp)[0];
  return {first, first + masters.size(wisp)};
}

std::optional<std::size_t> MainWindowTest::editableMaster() const {
  const hf::StrandSet& masters = *window_->lastResult()->masters;
  const hf::Camera camera = window_->viewport()->camera();
  std::optional<std::size_t> best;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < masters.strandCount(); ++i) {
    const std::size_t n = masters.size(i);
    if (n < 10) continue;
    const Eigen::Vector3d mid = masters.begin(i)[n / 2];
    const Eigen::Vector2d px = hf::projectToPixel(camera, mid);
    if (px.x() < 60 || px.y() < 60 || px.x() > camera.width - 60 || px.y() > camera.height - 60)
      continue;
    const Eigen::Vector2d d = hf::projectToPixel(camera, masters.begin(i)[n / 2 + 1]) -
                              hf::projectToPixel(camera, masters.begin(i)[n / 2 - 1]);
    if (std::abs(d.y()) < 2.0 * std::abs(d.x())) continue;
    const double distance = (mid - camera.position).norm();
    if (distance < bestDistance) {
      bestDistance = distance;
      best = i;
    }
  }
  return best;
}

std::optional<std::int32_t> MainWindowTest::pickWisp() {
  auto* members = window_->layersPanel()->findChild<QCheckBox*>("layer.members");
  if (!members) return std::nullopt;
  if (members->isChecked()) members->click();  // masters only: the click hits a master tube
  const auto master = editableMaster();
  if (!master) return std::nullopt;
  const auto nodes = masterNodes(*master);
  QTest::keyClick(window_->viewport(), Qt::Key_I);
  if (window_->viewport()->tool() != Tool::Pick) return std::nullopt;
  QTest::mouseClick(window_->viewport(), Qt::LeftButton, Qt::NoModifier,
                    pixelOf(nodes[nodes.size() / 2]));
  const auto& selection = window_->viewport()->selection();
  if (selection.size() != 1) return std::nullopt;
  return selection.front();
}

bool MainWindowTest::drawEdit(Qt::Key key, Tool tool,
                              const std::vector<std::vector<QPoint>>& strokes) {
  QTest::keyClick(window_->viewport(), key);
  if (window_->viewport()->tool() != tool) return false;
  QSignalSpy finished(window_->runner(), &hf::app::PipelineRunner::finished);
  for (const auto& stroke : strokes) drag(stroke);
  if (!settleAll(finished)) return false;
  return !finished.isEmpty();
}

void MainWindowTest::shoot(const QString& name) const {
  const QString folder = qEnvironmentVariable("HF_APP_TEST_SHOTS");
  if (folder.isEmpty() || !window_) return;
  QTest::qWait(200);
  window_->screen()->grabWindow(0).save(QDir(folder).filePath(name + ".png"));
}

// === Documents and generation

void MainWindowTest::opensTheDocumentAndGenerates() {
  const auto expected = hf::readDocument(smallDocument_.toStdString());
  QVERIFY(expected.has_value());
  QCOMPARE(window_->document() == *expected, true);
  QCOMPARE(window_->documentPath(), QFileInfo(smallDocument_).absoluteFilePath());
  QVERIFY(window_->undoStack()->isClean());
  QCOMPARE(window_->undoStack()->count(), 0);
  const auto result = window_->lastResult();
  QCOMPARE(window_->viewport()->result(), result);
  QCOMPARE(static_cast<int>(result->masters->strandCount()), kWisps);
  QCOMPARE(result->curves->size(), expected->curves.size());
  QCOMPARE(window_->curvesPanel()->curveCount(), static_cast<int>(expected->curves.size()));
  QVERIFY(window_->curvesPanel()->fitText(0).contains("cm"));
  // How well each curve was reproduced, as the report measures it.
  const auto fidelity = hf::curveFidelityOf(*result);
  QCOMPARE(fidelity.size(), expected->curves.size());
  QVERIFY(window_->curvesPanel()->reproducedText(0).contains("mm off"));
  QVERIFY(window_->curvesPanel()->reproducedText(0).contains(
      QString::number(1000.0 * fidelity[0].meanDistance, 'f', 1)));
  const std::size_t strands = result->masters->strandCount() + result->members->strandCount();
  QCOMPARE(window_->statisticsPanel()->valueText("strands"),
           QLocale().toString(static_cast<qulonglong>(strands)));
  QVERIFY(window_->windowTitle().contains("small.json"));
  shoot("01_opened");
}

void MainWindowTest::startsOnTheExampleHairstyle() {
  QSignalSpy finished(window_->runner(), &hf::app::PipelineRunner::finished);
  window_->openExample();
  QVERIFY(settle(finished));
  const auto example = hf::readDocument(dataFile("styles/fig10_straight.json").toStdString());
  QVERIFY(example.has_value());
  QCOMPARE(window_->document() == *example, true);
  QVERIFY(window_->documentPath().isEmpty());  // untitled: Save never overwrites the example
  QVERIFY2(window_->lastResult() != nullptr, qPrintable(window_->lastError()));
  QCOMPARE(static_cast<int>(window_->lastResult()->masters->strandCount()), example->wisps.count);
}

// === Sketching

void MainWindowTest::straightStrokeAddsACurveAndRegenerates() {
  const std::size_t before = window_->document().curves.size();
  const auto oldResult = window_->lastResult();
  const auto start = scalpPixel();
  QVERIFY(start);
  QVERIFY2(sketch(Tool::Straight, {line(*start, QPoint(-5, 9), 24)}),
           qPrintable(window_->lastError()));
  QCOMPARE(window_->document().curves.size(), before + 1);
  const hf::HairCurve& curve = window_->document().curves.back();
  QCOMPARE(curve.type, hf::CurveType::Straight);
  QVERIFY(curve.stroke.has_value());
  QCOMPARE(curve.stroke->camera.width, window_->viewport()->width());
  QVERIFY(window_->lastResult() != oldResult);
  QCOMPARE(window_->lastResult()->curves->size(), before + 1);
  QCOMPARE(window_->viewport()->result(), window_->lastResult());
  QCOMPARE(window_->undoStack()->count(), 1);
  QVERIFY(!window_->undoStack()->isClean());
  QVERIFY(window_->isWindowModified());
  QCOMPARE(window_->curvesPanel()->curveCount(), static_cast<int>(before + 1));
  shoot("02_straight");
}

void MainWindowTest::ponytailCircleThenTailAddsACurve() {
  const std::size_t before = window_->document().curves.size();
  const auto centre = scalpRingCentre(14, 8);
  QVERIFY(centre);
  std::vector<QPoint> circle;
  for (int i = 0; i <= 24; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 24.0;
    circle.push_back(*centre + QPoint(static_cast<int>(std::lround(14.0 * std::cos(a))),
                                      static_cast<int>(std::lround(8.0 * std::sin(a)))));
  }
  QVERIFY2(sketch(Tool::Ponytail, {circle, line(*centre, QPoint(2, 10), 20)}),
           qPrintable(window_->lastError()));
  QCOMPARE(window_->document().curves.size(), before + 1);
  const hf::HairCurve& curve = window_->document().curves.back();
  QCOMPARE(curve.type, hf::CurveType::Ponytail);
  QVERIFY(curve.stroke.has_value());
  QVERIFY(curve.circleStroke.has_value());
  QCOMPARE(window_->lastResult()->curves->size(), before + 1);
  const hf::CurveGeometry& fitted = window_->lastResult()->curves->back();
  QVERIFY(!fitted.circle.empty());
  QVERIFY(window_->curvesPanel()->fitText(static_cast<int>(before)).contains("O ("));
  window_->curvesPanel()->selectCurve(static_cast<int>(before));
  shoot("03_ponytail");
}

void MainWindowTest::curlStrokeAddsACurveWithFittedWaves() {
  const std::size_t before = window_->document().curves.size();
  const auto start = scalpPixel();
  QVERIFY(start);
  std::vector<QPoint> wave;
  for (int i = 0; i < 48; ++i) {
    const double x = 16.0 * std::sin(2.0 * std::numbers::pi * i / 12.0);
    wave.push_back(*start + QPoint(static_cast<int>(std::lround(x)) - i, 6 * i));
  }
  QVERIFY2(sketch(Tool::Curl, {wave}), qPrintable(window_->lastError()));
  QCOMPARE(window_->document().curves.size(), before + 1);
  QCOMPARE(window_->document().curves.back().type, hf::CurveType::Curl);
  const hf::CurveGeometry& fitted = window_->lastResult()->curves->back();
  QVERIFY(fitted.curl.amplitude > 0.0);
  QVERIFY(fitted.curl.frequency > 0.0);
  QVERIFY(window_->curvesPanel()->fitText(static_cast<int>(before)).contains("A "));
  shoot("04_curl");
}

void MainWindowTest::strokeOffTheScalpIsRefusedWithCoresReason() {
  const std::size_t before = window_->document().curves.size();
  QTest::keyClick(window_->viewport(), Qt::Key_S);
  QCOMPARE(window_->viewport()->tool(), Tool::Straight);
  drag(line(QPoint(12, 12), QPoint(4, 4), 12));  // the corner sees only the background
  QCOMPARE(window_->document().curves.size(), before);
  QCOMPARE(window_->undoStack()->count(), 0);
  QVERIFY(!window_->lastError().isEmpty());
  QVERIFY(!window_->runner()->busy());
  shoot("07_refused");
}

// Issue 9, item 9: a 4-pixel drag became a 2 mm curve that restyled the whole front.
void MainWindowTest::strokeOfAFewPixelsIsRefusedAndNothingChanges() {
  const hf::HairstyleDocument before = window_->document();
  const auto start = scalpPixel();
  QVERIFY(start);
  QTest::keyClick(window_->viewport(), Qt::Key_S);
  QCOMPARE(window_->viewport()->tool(), Tool::Straight);
  drag(line(*start, QPoint(0, 1), 5));  // 4 px
  QCOMPARE(window_->lastError(), QStringLiteral("Stroke not added: straight stroke: 4 px long, draw at least 8 px"));
  QCOMPARE(window_->document() == before, true);
  QCOMPARE(window_->undoStack()->count(), 0);
  QVERIFY(!window_->isWindowModified());
  QVERIFY(!window_->runner()->busy());
  QVERIFY(!window_->viewport()->strokePending());
  // A curl stroke of a few pixels too, named as a curl.
  QTest::keyClick(window_->viewport(), Qt::Key_C);
  QCOMPARE(window_->viewport()->tool(), Tool::Curl);
  drag(line(*start, QPoint(1, 1), 4));
  QVERIFY2(window_->lastError().startsWith(QStringLiteral("Stroke not added: curl stroke: ")),
           qPrintable(window_->lastError()));
  QCOMPARE(window_->undoStack()->count(), 0);
  shoot("08_short_refused");
}

// Issue 9, item 9: a ponytail circle on the nose was accepted and failed only after the tail.
void MainWindowTest::ponytailCircleOnTheFaceIsRefusedAtOnce() {
  const hf::HairstyleDocument before = window_->document();
  const auto nose = nosePixel();
  QVERIFY(nose);
  QTest::keyClick(window_->viewport(), Qt::Key_T);
  QCOMPARE(window_->viewport()->tool(), Tool::Ponytail);
  drag(ring(*nose, 8, 8));
  QVERIFY2(window_->lastError().startsWith(QStringLiteral("Stroke not added: ponytail circle: only ")),
           qPrintable(window_->lastError()));
  QVERIFY2(window_->lastError().contains(QStringLiteral("draw the circle on the scalp")),
           qPrintable(window_->lastError()));
  QVERIFY(!window_->viewport()->ponytailPending());  // the tail is not asked for
  QCOMPARE(window_->document() == before, true);
  QCOMPARE(window_->undoStack()->count(), 0);
  QVERIFY(!window_->isWindowModified());
  shoot("09_circle_refused");
}

void MainWindowTest::refusedTailKeepsTheCircle() {
  const auto centre = scalpRingCentre(14, 8);
  QVERIFY(centre);
  QTest::keyClick(window_->viewport(), Qt::Key_T);
  drag(ring(*centre, 14, 8));  // as ponytailCircleThenTailAddsACurve
  QVERIFY2(window_->viewport()->ponytailPending(), qPrintable(window_->lastError()));
  drag(line(QPoint(12, 12), QPoint(4, 4), 12));  // a tail from the background
  QCOMPARE(window_->lastError(),
           QStringLiteral("Stroke not added: ponytail tail: the stroke's first point misses the head"));
  QVERIFY(window_->viewport()->ponytailPending());  // only the tail is drawn again
  QCOMPARE(window_->undoStack()->count(), 0);
  QSignalSpy finished(window_->runner(), &hf::app::PipelineRunner::finished);
  drag(line(*centre, QPoint(2, 10), 20));
  QVERIFY(settle(finished));
  QCOMPARE(window_->undoStack()->count(), 1);
  QCOMPARE(window_->document().curves.back().type, hf::CurveType::Ponytail);
}

// Issue 9, item 9: a head that failed to load became the document's head (document modified,
// edits "not run yet").
void MainWindowTest::headThatFailsToLoadLeavesTheDocumentUntouched() {
  const hf::HairstyleDocument before = window_->document();
  const QString bad = QDir(folder_.path()).filePath("not_a_head.obj");
  {
    QFile file(bad);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("this is not a mesh\n");
  }
  window_->setHeadMesh(bad);
  QVERIFY2(window_->lastError().startsWith(QStringLiteral("Open head: ")), qPrintable(window_->lastError()));
  QVERIFY(!window_->lastError().contains('\n'));
  QCOMPARE(window_->document() == before, true);
  QCOMPARE(window_->undoStack()->count(), 0);
  QVERIFY(!window_->isWindowModified());
  QVERIFY(!window_->runner()->busy());
  // Opened as a file (File > Open of a mesh), it does not replace the document either.
  QVERIFY(!window_->openPath(QDir(folder_.path()).filePath("missing_head.obj")));
  QVERIFY2(window_->lastError().startsWith(QStringLiteral("Open head: ")), qPrintable(window_->lastError()));
  QCOMPARE(window_->document() == before, true);
  QCOMPARE(window_->documentPath(), QFileInfo(smallDocument_).absoluteFilePath());
  QCOMPARE(window_->undoStack()->count(), 0);
  QVERIFY(!window_->isWindowModified());
}

// Issue 9 leftover: Open Head read the mesh to check it, then the run read it again.
void MainWindowTest::openedHeadIsReadOnce() {
  const QString mesh = QDir(folder_.path()).filePath("mannequin.obj");
  QVERIFY(hf::writeObjMesh(hf::mannequinHead(), mesh.toStdString()));
  QSignalSpy ready(window_->runner(), &hf::app::PipelineRunner::resultReady);
  QSignalSpy finished(window_->runner(), &hf::app::PipelineRunner::finished);
  window_->setHeadMesh(mesh);
  QVERIFY2(settle(finished), qPrintable(window_->lastError()));
  QVERIFY(!ready.isEmpty());
  const auto result = ready.back().front().value<std::shared_ptr<const hf::PipelineResult>>();
  QVERIFY(result != nullptr);
  QVERIFY(QString::fromStdString(window_->document().head.mesh).endsWith(QStringLiteral("mannequin.obj")));
  QVERIFY(!result->recomputed[static_cast<std::size_t>(hf::Stage::Head)]);  // read once, when checked
  QVERIFY(result->recomputed[static_cast<std::size_t>(hf::Stage::Curves)]);
}

// === Undo and redo

void MainWindowTest::undoAndRedoRegenerate() {
  const std::size_t before = window_->document().curves.size();
  const auto start = scalpPixel();
  QVERIFY(start);
  QVERIFY2(sketch(Tool::Straight, {line(*start, QPoint(6, 9), 20)}),
           qPrintable(window_->lastError()));
  QCOMPARE(window_->document().curves.size(), before + 1);

  QSignalSpy finished(window_->runner(), &hf::app::PipelineRunner::finished);
  QTest::keySequence(window_.get(), QKeySequence(QStringLiteral("Ctrl+Z")));
  QVERIFY(settle(finished));
  QCOMPARE(window_->document().curves.size(), before);
  QCOMPARE(window_->lastResult()->curves->size(), before);
  QVERIFY(window_->undoStack()->isClean());

  finished.clear();
  QTest::keySequence(window_.get(), QKeySequence(QStringLiteral("Ctrl+Shift+Z")));
  QVERIFY(settle(finished));
  QCOMPARE(window_->document().curves.size(), before + 1);
  QCOMPARE(window_->lastResult()->curves->size(), before + 1);
  QCOMPARE(finished.count(), 1);
}

void MainWindowTest::deletingACurveFromThePanelIsUndoable() {
  const auto original = window_->document();
  hf::widgets::CurvesPanel* panel = window_->curvesPanel();
  panel->selectCurve(2);
  auto* button = panel->findChild<QPushButton*>("curves.delete");
  QVERIFY(button && button->isEnabled());
  QSignalSpy finished(window_->runner(), &hf::app::PipelineRunner::finished);
  QTest::mouseClick(button, Qt::LeftButton);
  QVERIFY(settle(finished));
  QCOMPARE(window_->document().curves.size(), original.curves.size() - 1);
  QCOMPARE(window_->document().curves[2] == original.curves[3], true);
  QCOMPARE(window_->lastResult()->curves->size(), original.curves.size() - 1);
  finished.clear();
  window_->undoStack()->undo();
  QVERIFY(settle(finished));
  QCOMPARE(window_->document() == original, true);
}

void MainWindowTest::parameterEditsAreMergedUndoableCommands() {
  auto* count = window_->parametersPanel()->findChild<QSpinBox*>("param.wisps.count");
  QVERIFY(count);
  QCOMPARE(count->value(), kWisps);
  QSignalSpy finished(window_->runner(), &hf::app::PipelineRunner::finished);
  // Two arrow steps and a typed value: one command, since they edit the same key.
  count->setFocus();
  QTest::keyClick(count, Qt::Key_Up);
  QTest::keyClick(count, Qt::Key_Up);
  QVERIFY(settle(finished));
  QCOMPARE(window_->document().wisps.count, kWisps + 2);
  count->selectAll();
  QTest::keyClicks(count, "24");
  QCOMPARE(window_->document().wisps.count, kWisps + 2);  // nothing until editing finishes
  QTest::keyClick(count, Qt::Key_Return);
  QVERIFY(settle(finished));
  QCOMPARE(window_->document().wisps.count, 24);
  QCOMPARE(static_cast<int>(window_->lastResult()->masters->strandCount()), 24);
  QCOMPARE(window_->undoStack()->count(), 1);
  QCOMPARE(window_->undoStack()->undoText(), QStringLiteral("Set wisps.count"));

  finished.clear();
  window_->undoStack()->undo();
  QVERIFY(settle(finished));
  QCOMPARE(window_->document().wisps.count, kWisps);
  QCOMPARE(count->value(), kWisps);
  QCOMPARE(static_cast<int>(window_->lastResult()->masters->strandCount()), kWisps);
}

void MainWindowTest::ctrlZInAParameterFieldUndoesTheDocument() {
  // Issue 10: with the focus in a spin box, Ctrl+Z undid the field's text, not the document.
  auto* count = window_->parametersPanel()->findChild<QSpinBox*>("param.wisps.count");
  QVERIFY(count);
  QSignalSpy finished(window_->runner(), &hf::app::PipelineRunner::finished);
  count->setFocus();
  QTest::keyClick(count, Qt::Key_Up);
  QVERIFY(settle(finished));
  QCOMPARE(window_->document().wisps.count, kWisps + 1);
  QCOMPARE(window_->undoStack()->index(), 1);
  QVERIFY(count->hasFocus());
  QTest::keyClick(count, Qt::Key_Z, Qt::ControlModifier);
  QVERIFY(settle(finished));
  QCOMPARE(window_->undoStack()->index(), 0);
  QCOMPARE(window_->document().wisps.count, kWisps);
  QCOMPARE(count->value(), kWisps);
  QCOMPARE(static_cast<int>(window_->lastResult()->masters->strandCount()), kWisps);
  // And Ctrl+Shift+Z redoes it, as the tool bar's Redo does.
  QTest::keyClick(count, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  QVERIFY(settle(finished));
  QCOMPARE(window_->undoStack()->index(), 1);
  QCOMPARE(window_->document().wisps.count, kWisps + 1);
  QCOMPARE(count->value(), kWisps + 1);
}

void MainWindowTest::failedRunKeepsTheLastResultAndNamesTheKey() {
  const auto good = window_->lastResult();
  hf::HairstyleDocument bad = window_->document();
  bad.grid.cell = -1.0;
  QSignalSpy finished(window_->runner(), &hf::app::PipelineRunner::finished);
  emit window_->parametersPanel()->documentEdited(bad);
  QVERIFY(settle(finished));
  QCOMPARE(finished.count(), 1);
  QCOMPARE(finished.first().first().toBool(), false);
  QCOMPARE(window_->lastResult(), good);
  QCOMPARE(window_->viewport()->result(), good);
  QVERIFY2(window_->lastError().contains("grid.cell"), qPrintable(window_->lastError()));
  finished.clear();
  window_->undoStack()->undo();
  QVERIFY(settle(finished));
  QVERIFY(window_->lastError().isEmpty());
  QVERIFY(window_->lastResult() != good);
}

// === Layers

void MainWindowTest::layerTogglesReachTheSceneAndFieldLayers() {
  using hf::widgets::FieldLayer;
  using hf::widgets::Layer;
  hf::widgets::LayersPanel* panel = window_->layersPanel();
  hf::widgets::HairViewport* viewport = window_->viewport();
  const struct {
    const char* name;
    Layer layer;
  } scene[] = {{"layer.head", Layer::Head},       {"layer.scalp", Layer::Scalp},
               {"layer.masters", Layer::Masters}, {"layer.members", Layer::Members},
               {"layer.curves", Layer::Curves},   {"layer.regions", Layer::Regions}};
  for (const auto& entry : scene) {
    auto* box = panel->findChild<QCheckBox*>(entry.name);
    QVERIFY2(box, entry.name);
    QCOMPARE(box->isChecked(), viewport->scene().layerVisible(entry.layer));
    box->click();
    QCOMPARE(viewport->scene().layerVisible(entry.layer), box->isChecked());
    box->click();
    QCOMPARE(viewport->scene().layerVisible(entry.layer), box->isChecked());
  }
  const struct {
    const char* name;
    FieldLayer layer;
  } field[] = {{"field.constraints", FieldLayer::Constraints},
               {"field.glyphs", FieldLayer::Glyphs},
               {"field.weak", FieldLayer::WeakNodes},
               {"field.streamlines", FieldLayer::Streamlines},
               {"field.colorbar", FieldLayer::ColorBar}};
  for (const auto& entry : field) {
    auto* box = panel->findChild<QCheckBox*>(entry.name);
    QVERIFY2(box, entry.name);
    QCOMPARE(viewport->fieldLayers().layerVisible(entry.layer), false);
    box->click();
    QCOMPARE(viewport->fieldLayers().layerVisible(entry.layer), true);
  }
  QVERIFY(viewport->fieldLayers().glyphCount() > 0);
  QVERIFY(viewport->fieldLayers().constraintArrowCount() > 0);

  auto* mode = panel->findChild<QComboBox*>("glyphs.mode");
  QVERIFY(mode);
  mode->setCurrentIndex(mode->findData(static_cast<int>(hf::widgets::GlyphMode::Slice)));
  QCOMPARE(viewport->fieldLayers().glyphMode(), hf::widgets::GlyphMode::Slice);
  auto* coloring = panel->findChild<QComboBox*>("strands.coloring");
  QVERIFY(coloring);
  coloring->setCurrentIndex(
      coloring->findData(static_cast<int>(hf::widgets::StrandColoring::StopReason)));
  QCOMPARE(viewport->strandColoring(), hf::widgets::StrandColoring::StopReason);
  shoot("05_layers");
  // View state only: the document is untouched.
  QCOMPARE(window_->undoStack()->count(), 0);
}

// === Files

void MainWindowTest::saveThenOpenRoundTrips() {
  const QString saved = QDir(folder_.path()).filePath("saved/round_trip.json");
  QVERIFY(QDir().mkpath(QFileInfo(saved).absolutePath()));
  // Make the document differ from the file it came from, then save it elsewhere.
  const auto start = scalpPixel();
  QVERIFY(start);
  QVERIFY2(sketch(Tool::Straight, {line(*start, QPoint(-6, 8), 20)}),
           qPrintable(window_->lastError()));
  QVERIFY(window_->saveDocumentAs(saved));
  QVERIFY(window_->undoStack()->isClean());
  QCOMPARE(window_->documentPath(), QFileInfo(saved).absoluteFilePath());
  const auto read = hf::readDocument(saved.toStdString());
  QVERIFY2(read.has_value(), read.has_value() ? "" : read.error().message.c_str());
  QCOMPARE(*read == window_->document(), true);
  const hf::HairstyleDocument written = window_->document();

  QSignalSpy finished(window_->runner(), &hf::app::PipelineRunner::finished);
  QVERIFY(window_->openDocument(smallDocument_));
  QVERIFY(settle(finished));
  QCOMPARE(window_->document().curves.size(), written.curves.size() - 1);
  finished.clear();
  QVERIFY(window_->openDocument(saved));
  QVERIFY(settle(finished));
  QCOMPARE(window_->document() == written, true);
  QCOMPARE(window_->undoStack()->count(), 0);
  QCOMPARE(window_->lastResult()->curves->size(), written.curves.size());

  const QStringList recent = QSettings().value("recentFiles").toStringList();
  QVERIFY(!recent.isEmpty());
  QCOMPARE(recent.first(), QFileInfo(saved).absoluteFilePath());

  // A missing file is reported and changes nothing.
  QVERIFY(!window_->openDocument(QDir(folder_.path()).filePath("missing.json")));
  QCOMPARE(window_->document() == written, true);
  QVERIFY(!window_->lastError().isEmpty());
}

// === Probe and pick

void MainWindowTest::probeReportsTheFieldAtAGridNode() {
  // With every scene layer hidden, the probe reads the plane through the focal point: take the
  // constrained node nearest that plane whose pixel is in the view, and move the focal point
  // along the line of sight to the node's depth (the view itself does not change), so the
  // probe's plane passes through it whatever the framing of the hair.
  for (const char* name :
       {"layer.head", "layer.scalp", "layer.masters", "layer.members", "layer.curves"}) {
    auto* box = window_->layersPanel()->findChild<QCheckBox*>(name);
    QVERIFY(box);
    if (box->isChecked()) box->click();
  }
  const auto result = window_->lastResult();
  const hf::VectorField& field = *result->field;
  const hf::Camera camera = window_->viewport()->camera();
  const Eigen::Vector3d forward = (camera.focalPoint - camera.position).normalized();
  std::optional<std::int64_t> node;
  double bestDepth = std::numeric_limits<double>::infinity();
  for (std::int64_t i = 0; i < field.grid.nodeCount(); ++i) {
    if (field.constrained[static_cast<std::size_t>(i)] == 0) continue;
    const auto ijk = field.grid.ijk(i);
    bool interior = true;  // a boundary node's probe may land just outside the grid
    for (int a = 0; a < 3; ++a)
      interior = interior && ijk[a] > 0 && ijk[a] < field.grid.dims[a] - 1;
    if (!interior) continue;
    const Eigen::Vector3d p = field.grid.position(i);
    const double depth = std::abs((p - camera.focalPoint).dot(forward));
    const Eigen::Vector2d px = hf::projectToPixel(camera, p);
    if (px.x() < 5 || px.y() < 5 || px.x() > camera.width - 5 || px.y() > camera.height - 5)
      continue;
    if (depth < bestDepth) {
      bestDepth = depth;
      node = i;
    }
  }
  QVERIFY(node);
  if (bestDepth > 0.0) {
    const Eigen::Vector3d focal =
        camera.position + (field.grid.position(*node) - camera.position).dot(forward) * forward;
    vtkCamera* vtk = window_->viewport()->scene().renderer()->GetActiveCamera();
    vtk->SetFocalPoint(focal.x(), focal.y(), focal.z());
    window_->viewport()->renderStill();
    const hf::Camera moved = window_->viewport()->camera();
    QVERIFY(std::abs((field.grid.position(*node) - moved.focalPoint).dot(forward)) < 1e-9);
  }

  QTest::keyClick(window_->viewport(), Qt::Key_P);
  QCOMPARE(window_->viewport()->tool(), Tool::Probe);
  QSignalSpy probed(window_->viewport(), &hf::widgets::HairViewport::probed);
  QTest::mouseClick(window_->viewport(), Qt::LeftButton, Qt::NoModifier,
                    pixelOf(field.grid.position(*node)));
  QVERIFY(!probed.isEmpty());
  const auto probe = probed.last().first().value<hf::FieldProbe>();
  const hf::FieldProbe expected =
      hf::probeField(field, probe.position, window_->document().field.sampling);
  const Eigen::Vector3d target = field.grid.position(*node);
  QVERIFY2(probe.insideGrid,
           qPrintable(QStringLiteral("probed (%1, %2, %3) for node at (%4, %5, %6)")
                          .arg(probe.position.x())
                          .arg(probe.position.y())
                          .arg(probe.position.z())
                          .arg(target.x())
                          .arg(target.y())
                          .arg(target.z())));
  QCOMPARE(probe.node, *node);
  QCOMPARE(probe.node, expected.node);
  QVERIFY(probe.constrained);
  QCOMPARE(probe.curve, field.curve[static_cast<std::size_t>(*node)]);
  QCOMPARE(probe.hops, 0);
  QVERIFY((probe.vector - expected.vector).norm() < kVectorTolerance);
  QVERIFY(std::abs(probe.magnitude - expected.magnitude) < kVectorTolerance);
  const hf::widgets::InspectorPanel* inspector = window_->inspectorPanel();
  QCOMPARE(inspector->valueText("magnitude"), QString::number(expected.magnitude, 'f', 4));
  QVERIFY2(inspector->valueText("constrained").contains(QStringLiteral("#%1").arg(probe.curve)),
           qPrintable(inspector->valueText("constrained")));
  QCOMPARE(inspector->valueText("hops"), QStringLiteral("0"));
  shoot("06_probe");
}

void MainWindowTest::pickShowsTheStrandInTheInspector() {
  auto* members = window_->layersPanel()->findChild<QCheckBox*>("layer.members");
  QVERIFY(members);
  members->click();  // masters only
  const hf::StrandSet& masters = *window_->lastResult()->masters;
  const Eigen::Vector3d eye = window_->viewport()->camera().position;
  std::size_t nearest = 0;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < masters.strandCount(); ++i) {
    if (masters.size(i) < 4) continue;
    const double d = (masters.begin(i)[masters.size(i) / 2] - eye).norm();
    if (d < bestDistance) {
      bestDistance = d;
      nearest = i;
    }
  }
  QTest::keyClick(window_->viewport(), Qt::Key_I);
  QCOMPARE(window_->viewport()->tool(), Tool::Pick);
  QSignalSpy picked(window_->viewport(), &hf::widgets::HairViewport::strandPicked);
  QTest::mouseClick(window_->viewport(), Qt::LeftButton, Qt::NoModifier,
                    pixelOf(masters.begin(nearest)[masters.size(nearest) / 2]));
  QVERIFY2(!picked.isEmpty(), "no strand under the pointer");
  const auto report = picked.last().first().value<hf::widgets::StrandReport>();
  QVERIFY(report.master);
  const hf::widgets::InspectorPanel* inspector = window_->inspectorPanel();
  QCOMPARE(inspector->valueText("wisp"), QString::number(report.wisp));
  QCOMPARE(inspector->valueText("kind"), QStringLiteral("master"));
  QCOMPARE(inspector->valueText("nodes"), QString::number(report.nodes));
  QCOMPARE(inspector->valueText("stop"), QString::fromLatin1(hf::stopReasonName(report.stop)));
}

void MainWindowTest::exportsStrandsFieldAndScreenshot() {
  const QDir dir(folder_.path());
  for (const char* name : {"strands.vtp", "strands.obj", "strands.hair", "strands.usda"}) {
    QVERIFY2(window_->exportStrands(dir.filePath(name)), qPrintable(window_->lastError()));
    QVERIFY(QFileInfo(dir.filePath(name)).size() > 0);
  }
  QVERIFY(window_->exportField(dir.filePath("field.vti")));
  QVERIFY(QFileInfo(dir.filePath("field.vti")).size() > 0);
  QVERIFY(window_->saveScreenshot(dir.filePath("shot.png")));
  const QImage shot(dir.filePath("shot.png"));
  QVERIFY(!shot.isNull());
  QVERIFY(shot.width() >= window_->viewport()->width());
  QVERIFY(!window_->exportStrands(dir.filePath("strands.unknown")));
  QVERIFY(window_->lastError().contains("unknown") || window_->lastError().contains("extension"));
}

// === Runner

void MainWindowTest::runnerComputesOnlyTheNewestDocument() {
  hf::app::PipelineRunner runner;
  std::vector<int> computed;
  QObject::connect(
      &runner, &hf::app::PipelineRunner::resultReady, &runner,
      [&](std::shared_ptr<const hf::PipelineResult>, const hf::HairstyleDocument& document,
          double) { computed.push_back(document.wisps.count); });
  QSignalSpy finished(&runner, &hf::app::PipelineRunner::finished);
  hf::HairstyleDocument document = window_->document();
  const std::filesystem::path base = QFileInfo(smallDocument_).absolutePath().toStdString();
  for (const int count : {11, 12, 13}) {
    document.wisps.count = count;
    runner.submit(document, base);
  }
  QVERIFY(runner.busy());
  QVERIFY(finished.wait(kRunTimeoutMs));
  QCOMPARE(finished.count(), 1);
  QVERIFY(!runner.busy());
  QVERIFY(!computed.empty());
  QCOMPARE(computed.back(), 13);
  for (const int count : computed) QVERIFY(count != 12);  // replaced while queued, never run
}

// === Dialogs

void MainWindowTest::aboutBoxShowsTheLicenceAndHeadAttributions() {
  auto* about = window_->findChild<QAction*>("action.about");
  QVERIFY(about);
  QString text;
  QTimer::singleShot(300, window_.get(), [&] {
    auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
    if (!dialog) return;
    if (const auto* browser = dialog->findChild<QTextBrowser*>()) text = browser->toPlainText();
    shoot("08_about");
    dialog->reject();
  });
  about->trigger();  // returns when the dialog closes
  QVERIFY2(text.contains("GPL-3.0-or-later"), qPrintable(text));
  QVERIFY(text.contains("Lee Perry-Smith"));
  QVERIFY(text.contains("Advanced Micro Devices"));
  QVERIFY(text.contains("Wang B, Sun ZX, Zhang Y"));
}

void MainWindowTest::closingWithUnsavedChangesAsksFirst() {
  hf::HairstyleDocument changed = window_->document();
  changed.seed = 7;
  QSignalSpy finished(window_->runner(), &hf::app::PipelineRunner::finished);
  emit window_->parametersPanel()->documentEdited(changed);
  QVERIFY(settle(finished));
  QVERIFY(window_->isWindowModified());
  bool asked = false;
  QTimer::singleShot(300, window_.get(), [&] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box) return;
    asked = true;
    shoot("09_unsaved");
    box->button(QMessageBox::Cancel)->click();
  });
  QVERIFY(!window_->close());
  QVERIFY(asked);
  QVERIFY(window_->isVisible());
  // Back to the saved state: the window closes without asking and remembers its layout.
  window_->undoStack()->undo();
  QVERIFY(settle(finished));
  QVERIFY(window_->undoStack()->isClean());
  QVERIFY(window_->close());
  QVERIFY(QSettings().contains("window/state"));
  QVERIFY(QSettings().contains("window/geometry"));
}

// === Wisp edits (§2.2)

void MainWindowTest::editToolsAreOnTheToolBar() {
  const struct {
    const char* name;
    Qt::Key key;
    Tool tool;
  } tools[] = {{"tool.lasso", Qt::Key_L, Tool::Lasso},
               {"tool.cut", Qt::Key_X, Tool::Cut},
               {"tool.curl edit", Qt::Key_U, Tool::CurlEdit},
               {"tool.drag", Qt::Key_D, Tool::Drag},
               {"tool.regenerate", Qt::Key_G, Tool::Regenerate}};
  for (const auto& tool : tools) {
    auto* action = window_->findChild<QAction*>(tool.name);
    QVERIFY2(action, tool.name);
    QCOMPARE(action->shortcut(), QKeySequence(tool.key));
    QVERIFY(!action->icon().isNull());
    QTest::keyClick(window_->viewport(), tool.key);
    QCOMPARE(window_->viewport()->tool(), tool.tool);
    QVERIFY(action->isChecked());
  }
  // Selection reaches the panel, and its Clear button clears the viewport's.
  window_->viewport()->setSelection({1, 4});
  QVERIFY2(window_->editsPanel()->selectionText().contains("2"),
           qPrintable(window_->editsPanel()->selectionText()));
  emit window_->editsPanel()->selectionClearRequested();
  QVERIFY(window_->viewport()->selection().empty());
}

void MainWindowTest::cutStrokeShortensThePickedMaster() {
  const auto wisp = pickWisp();
  QVERIFY2(wisp, "the Pick click selected no single wisp");
  const auto w = static_cast<std::size_t>(*wisp);
  const auto before = window_->lastResult();
  const auto nodes = masterNodes(w);
  const QPoint mid = pixelOf(nodes[nodes.size() / 2]);
  QVERIFY2(drawEdit(Qt::Key_X, Tool::Cut, {line(mid - QPoint(40, 0), QPoint(5, 0), 17)}),
           qPrintable(window_->lastError()));
  QCOMPARE(window_->document().edits.size(), std::size_t{1});
  const hf::WispEdit& edit = window_->document().edits.front();
  QCOMPARE(edit.type, hf::EditType::Cut);
  QCOMPARE(edit.wisps, std::vector<std::int32_t>{*wisp});
  const auto result = window_->lastResult();
  QVERIFY2((*result->editReports)[0].applied, (*result->editReports)[0].message.c_str());
  QVERIFY(result->masters->size(w) < nodes.size());
  for (std::size_t i = 0; i < result->masters->strandCount(); ++i) {
    if (i == w) continue;
    QVERIFY(sameStrand(*result->masters, *before->masters, i));
  }
  QCOMPARE(window_->editsPanel()->editCount(), 1);
  QCOMPARE(window_->undoStack()->count(), 1);
  // A few wisps selected over the cut, for the screenshot.
  window_->viewport()->setSelection({*wisp, (*wisp + 1) % kWisps, (*wisp + 2) % kWisps});
  shoot("10_cut");

  QSignalSpy finished(window_->runner(), &hf::app::PipelineRunner::finished);
  window_->undoStack()->undo();
  QVERIFY(settleAll(finished));
  QVERIFY(window_->document().edits.empty());
  QCOMPARE(window_->lastResult()->masters->size(w), nodes.size());
  QCOMPARE(window_->editsPanel()->editCount(), 0);
}

void MainWindowTest::dragMovesTheGrabbedNode() {
  const auto master = editableMaster();
  QVERIFY(master);
  const auto w = static_cast<std::int32_t>(*master);
  window_->viewport()->setSelection({w});
  const auto nodes = masterNodes(*master);
  const std::size_t node = nodes.size() / 2;
  const QPoint start = pixelOf(nodes[node]);
  QVERIFY2(drawEdit(Qt::Key_D, Tool::Drag, {line(start, QPoint(5, 0), 9)}),
           qPrintable(window_->lastError()));
  QCOMPARE(window_->document().edits.size(), std::size_t{1});
  const hf::WispEdit& edit = window_->document().edits.front();
  QCOMPARE(edit.type, hf::EditType::Drag);
  QVERIFY(std::find(edit.wisps.begin(), edit.wisps.end(), w) != edit.wisps.end());
  QCOMPARE(edit.node, static_cast<std::int32_t>(node));
  // Issue 9: the grab as a fraction of the master, and where the chosen hair is.
  QVERIFY(std::abs(edit.grab - static_cast<double>(node) / static_cast<double>(nodes.size() - 1)) < 1e-12);
  QCOMPARE(edit.roots.size(), edit.wisps.size());
  QVERIFY(std::find(edit.roots.begin(), edit.roots.end(), nodes.front()) != edit.roots.end());
  QVERIFY(edit.translation.norm() > 0.005);
  QVERIFY((*window_->lastResult()->editReports)[0].applied);
  const auto moved = masterNodes(*master);
  // A drag that stretches a segment past 1.5 l resamples the master (issue 9): as many nodes or
  // more, and the grabbed node's place moved by the drag.
  QVERIFY(moved.size() >= nodes.size());
  const Eigen::Vector3d target = nodes[node] + edit.translation;
  double nearestToTarget = std::numeric_limits<double>::infinity();
  for (const auto& p : moved) nearestToTarget = std::min(nearestToTarget, (p - target).norm());
  QVERIFY2(nearestToTarget < window_->document().growth.step, qPrintable(QString::number(nearestToTarget)));
  QCOMPARE(moved.front(), nodes.front());  // the root never moves

  QSignalSpy finished(window_->runner(), &hf::app::PipelineRunner::finished);
  window_->undoStack()->undo();
  QVERIFY(settleAll(finished));
  QVERIFY(window_->document().edits.empty());
  QVERIFY((masterNodes(*master)[node] - nodes[node]).norm() < 1e-12);
}

void MainWindowTest::curlEditStrokeCurlsTheSelection() {
  const auto master = editableMaster();
  QVERIFY(master);
  const auto w = static_cast<std::int32_t>(*master);
  window_->viewport()->setSelection({w});
  const auto nodes = masterNodes(*master);
  const QPoint top = pixelOf(nodes[nodes.size() / 4]);
  std::vector<QPoint> wave;
  for (int i = 0; i < 48; ++i) {
    const double x = 16.0 * std::sin(2.0 * std::numbers::pi * i / 12.0);
    wave.push_back(top + QPoint(static_cast<int>(std::lround(x)), 4 * i));
  }
  QVERIFY2(drawEdit(Qt::Key_U, Tool::CurlEdit, {wave}), qPrintable(window_->lastError()));
  QCOMPARE(window_->document().edits.size(), std::size_t{1});
  QCOMPARE(window_->document().edits.front().type, hf::EditType::Curl);
  QCOMPARE(window_->document().edits.front().wisps, std::vector<std::int32_t>{w});
  const auto& report = (*window_->lastResult()->editReports)[0];
  QVERIFY2(report.applied, report.message.c_str());
  QVERIFY(masterNodes(*master) != nodes);
  QVERIFY(window_->lastResult()->edited->at(*master));

  QSignalSpy finished(window_->runner(), &hf::app::PipelineRunner::finished);
  window_->undoStack()->undo();
  QVERIFY(settleAll(finished));
  QVERIFY(window_->document().edits.empty());
  QVERIFY(masterNodes(*master) == nodes);
}

void MainWindowTest::regenerateStrokeRegrowsTheSelection() {
  const auto master = editableMaster();
  QVERIFY(master);
  const auto w = static_cast<std::int32_t>(*master);
  window_->viewport()->setSelection({w});
  const auto before = window_->lastResult();
  const auto start = scalpPixel(masterNodes(*master).front());
  QVERIFY(start);
  QVERIFY2(drawEdit(Qt::Key_G, Tool::Regenerate, {line(*start, QPoint(8, 6), 24)}),
           qPrintable(window_->lastError()));
  QCOMPARE(window_->document().edits.size(), std::size_t{1});
  const hf::WispEdit& edit = window_->document().edits.front();
  QCOMPARE(edit.type, hf::EditType::Regenerate);
  QCOMPARE(edit.wisps, std::vector<std::int32_t>{w});
  QCOMPARE(edit.curves.size(), std::size_t{1});
  QVERIFY(edit.curves.front().stroke.has_value());
  const auto result = window_->lastResult();
  QVERIFY2((*result->editReports)[0].applied, (*result->editReports)[0].message.c_str());
  for (std::size_t i = 0; i < result->masters->strandCount(); ++i) {
    QCOMPARE(sameStrand(*result->masters, *before->masters, i), i != *master);
  }

  QSignalSpy finished(window_->runner(), &hf::app::PipelineRunner::finished);
  window_->undoStack()->undo();
  QVERIFY(settleAll(finished));
  QVERIFY(window_->document().edits.empty());

  // A stroke off the scalp is refused before anything is added.
  QTest::keyClick(window_->viewport(), Qt::Key_G);
  drag(line(QPoint(12, 12), QPoint(4, 4), 12));
  QVERIFY(window_->document().edits.empty());
  QVERIFY(!window_->lastError().isEmpty());
}

void MainWindowTest::cutThatCrossesNothingIsReportedAndNotKept() {
  const auto master = editableMaster();
  QVERIFY(master);
  window_->viewport()->setSelection({static_cast<std::int32_t>(*master)});
  const auto before = masterNodes(*master);
  // Refused where it is drawn (issue 10), so no edit is added and nothing runs.
  QTest::keyClick(window_->viewport(), Qt::Key_X);
  QCOMPARE(window_->viewport()->tool(), Tool::Cut);
  drag(line(QPoint(12, 12), QPoint(5, 0), 12));
  QVERIFY(window_->document().edits.empty());
  QCOMPARE(window_->undoStack()->count(), 0);
  QVERIFY(!window_->undoStack()->canRedo());
  QCOMPARE(window_->lastError(),
           QStringLiteral("Edit not added: cut stroke: crosses no selected master (1 selected); draw across one"));
  QVERIFY(masterNodes(*master) == before);
  QCOMPARE(window_->editsPanel()->editCount(), 0);
}

void MainWindowTest::clickRow(const char* name, int row, int column,
                              Qt::KeyboardModifiers modifiers) {
  auto* list = window_->findChild<QTreeWidget*>(name);
  QVERIFY(list != nullptr);
  QTreeWidgetItem* item = list->topLevelItem(row);
  QVERIFY(item != nullptr);
  list->scrollToItem(item);
  const QRect rect = list->visualItemRect(item);
  const int x = list->header()->sectionViewportPosition(column) + 4;
  QTest::mouseClick(list->viewport(), Qt::LeftButton, modifiers, QPoint(x, rect.center().y()));
}

void MainWindowTest::wispsListSelectsAndFollowsTheView() {
  auto* panel = window_->wispsPanel();
  QCOMPARE(panel->wispCount(), kWisps);
  window_->findChild<QDockWidget*>("wispsDock")->raise();
  QTest::qWait(20);
  // A click selects the row's wisp in the view; Ctrl+click adds one, and again removes it.
  const std::int32_t first = panel->wispAt(2);
  const std::int32_t second = panel->wispAt(5);
  clickRow("wisps.list", 2, 0);
  QCOMPARE(window_->viewport()->selection(), std::vector<std::int32_t>{first});
  QCOMPARE(window_->editsPanel()->selectionText(), QStringLiteral("1 wisp: %1").arg(first));
  clickRow("wisps.list", 5, 0, Qt::ControlModifier);
  std::vector<std::int32_t> both{first, second};
  std::sort(both.begin(), both.end());
  QCOMPARE(window_->viewport()->selection(), both);
  shoot("11_wisps");
  clickRow("wisps.list", 5, 0, Qt::ControlModifier);
  QCOMPARE(window_->viewport()->selection(), std::vector<std::int32_t>{first});
  // A selection made in the view shows in the list.
  window_->viewport()->setSelection({3, 7});
  QCOMPARE(panel->selectedWisps(), (std::vector<std::int32_t>{3, 7}));
  // The list keeps up with new results.
  QCOMPARE(panel->wispText(first, hf::widgets::WispsPanel::Column::Nodes).toULongLong(),
           static_cast<qulonglong>(window_->lastResult()->masters->size(
               static_cast<std::size_t>(first))));
}

void MainWindowTest::editsPanelEnableAndRemoveUpdateTheHair() {
  const auto wisp = pickWisp();
  QVERIFY2(wisp, "the Pick click selected no single wisp");
  const auto w = static_cast<std::size_t>(*wisp);
  const auto nodes = masterNodes(w);
  const QPoint mid = pixelOf(nodes[nodes.size() / 2]);
  QVERIFY2(drawEdit(Qt::Key_X, Tool::Cut, {line(mid - QPoint(40, 0), QPoint(5, 0), 17)}),
           qPrintable(window_->lastError()));
  const std::size_t cut = window_->lastResult()->masters->size(w);
  QVERIFY(cut < nodes.size());
  window_->findChild<QDockWidget*>("editsDock")->raise();
  QTest::qWait(20);

  // Unchecking the enabled box replays without the cut; checking it cuts again.
  QSignalSpy finished(window_->runner(), &hf::app::PipelineRunner::finished);
  clickRow("edits.list", 0, 3);
  QVERIFY(settleAll(finished));
  QVERIFY(!window_->document().edits.front().enabled);
  QVERIFY(!window_->editsPanel()->editEnabled(0));
  QCOMPARE(window_->lastResult()->masters->size(w), nodes.size());
  finished.clear();
  clickRow("edits.list", 0, 3);
  QVERIFY(settleAll(finished));
  QVERIFY(window_->document().edits.front().enabled);
  QCOMPARE(window_->lastResult()->masters->size(w), cut);

  // Remove drops the edit and the hair grows back; undo restores it.
  clickRow("edits.list", 0, 1);
  auto* remove = window_->editsPanel()->findChild<QPushButton*>("edits.remove");
  QVERIFY(remove != nullptr && remove->isEnabled());
  finished.clear();
  QTest::mouseClick(remove, Qt::LeftButton);
  QVERIFY(settleAll(finished));
  QVERIFY(window_->document().edits.empty());
  QCOMPARE(window_->editsPanel()->editCount(), 0);
  QCOMPARE(window_->lastResult()->masters->size(w), nodes.size());
  finished.clear();
  window_->undoStack()->undo();
  QVERIFY(settleAll(finished));
  QCOMPARE(window_->document().edits.size(), std::size_t{1});
  QCOMPARE(window_->lastResult()->masters->size(w), cut);
}

HF_APP_TEST(MainWindowTest);

#include "main_window_test.moc"
