// SPDX-License-Identifier: GPL-3.0-or-later
// The field panel of issue 11 in the real window: the fill-layer slider and play button drive
// the glyphs and the statistics' layer plot (§1), and the A/B comparison with the Laplace solve
// draws the angle between the fields on the slice and toggles the viewport's field and hair
// (§3). Needs an X display (skips without one).
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <memory>

#include "app/app_test.h"
#include "field_comparison.h"
#include "hf/field/fill_layers.h"
#include "hf/io/document_io.h"
#include "hf/widgets/angle_map.h"
#include "hf/widgets/hair_viewport.h"
#include "hf/widgets/layer_player.h"
#include "hf/widgets/layer_plot.h"
#include "hf/widgets/layers_panel.h"
#include "hf/widgets/statistics_panel.h"
#include "main_window.h"
#include "pipeline_runner.h"

namespace {

constexpr int kRunTimeoutMs = 120000;

class FieldPanelTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void init();
  void cleanup();
  void layerSliderSpansTheFillAndDrivesGlyphsAndPlot();
  void playStepsThroughTheLayersAndStops();
  void angleMapIsZeroWhereTheFieldsAgree();
  void toggleSwitchesTheFieldAndHairShown();
  void otherFieldMethodFlipsTheMethod();

 private:
  bool compare();

  QTemporaryDir folder_;
  QString document_;
  std::unique_ptr<hf::app::MainWindow> window_;
  bool haveDisplay_ = false;
};

void FieldPanelTest::initTestCase() {
  haveDisplay_ = hf::test::haveDisplay();
  if (!haveDisplay_) QSKIP("no X display");
  QVERIFY(folder_.isValid());
  auto example = hf::readDocument(
      QDir(QStringLiteral(HF_TEST_DATA_DIR)).filePath("styles/fig10_straight.json").toStdString());
  QVERIFY(example.has_value());
  example->wisps.count = 24;
  example->wisps.strands = 4;
  document_ = QDir(folder_.path()).filePath("small.json");
  QVERIFY(hf::writeDocument(*example, document_.toStdString()).has_value());
}

void FieldPanelTest::init() {
  if (!haveDisplay_) QSKIP("no X display");
  window_ = std::make_unique<hf::app::MainWindow>();
  window_->resize(1400, 900);
  window_->show();
  QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  QSignalSpy finished(window_->runner(), &hf::app::PipelineRunner::finished);
  QVERIFY(window_->openDocument(document_));
  QElapsedTimer clock;
  clock.start();
  while (window_->runner()->busy() && clock.elapsed() < kRunTimeoutMs) finished.wait(1000);
  QCoreApplication::processEvents();
  QVERIFY2(window_->lastResult() && window_->lastResult()->field,
           qPrintable(window_->lastError()));
}

void FieldPanelTest::cleanup() { window_.reset(); }

void FieldPanelTest::layerSliderSpansTheFillAndDrivesGlyphsAndPlot() {
  const auto& field = *window_->lastResult()->field;
  const auto layers = hf::fillLayers(field);
  QVERIFY(layers.size() > 3);
  auto* slider = window_->layersPanel()->findChild<QSlider*>(QStringLiteral("fill.layer"));
  QVERIFY(slider != nullptr);
  QCOMPARE(slider->maximum() - slider->minimum() + 1, static_cast<int>(layers.size()));
  QCOMPARE(slider->value(), slider->maximum());  // all layers at first
  auto& glyphs = window_->viewport()->fieldLayers();
  QCOMPARE(glyphs.fillLayer(), hf::widgets::kAllLayers);
  // The plot: one point per layer, no mark while every layer is shown.
  const hf::widgets::LayerPlot* plot = window_->statisticsPanel()->layerPlot();
  QCOMPARE(plot->pointCount(), static_cast<int>(layers.size()));
  QCOMPARE(plot->currentLayer(), -1);

  slider->setValue(2);
  QCOMPARE(glyphs.fillLayer(), 2);
  QCOMPARE(plot->currentLayer(), 2);
  // Glyphs and weak points are the sampled nodes with hops <= 2 (every stride-th node).
  const int stride = glyphs.stride();
  int sampled = 0;
  const auto& dims = field.grid.dims;
  for (int k = 0; k < dims[2]; k += stride) {
    for (int j = 0; j < dims[1]; j += stride) {
      for (int i = 0; i < dims[0]; i += stride) {
        const std::int32_t hops = field.hops[static_cast<std::size_t>(field.grid.index(i, j, k))];
        if (hops >= 0 && hops <= 2) ++sampled;
      }
    }
  }
  QVERIFY(sampled > 0);
  QCOMPARE(glyphs.glyphCount() + glyphs.weakNodeCount(), sampled);
  QVERIFY(window_->statisticsPanel()->valueText("layer").startsWith(QStringLiteral("Layer 2:")));
}

void FieldPanelTest::playStepsThroughTheLayersAndStops() {
  hf::widgets::LayerPlayer* player = window_->layersPanel()->layerPlayer();
  auto& glyphs = window_->viewport()->fieldLayers();
  player->setInterval(1);
  QSignalSpy changed(player, &hf::widgets::LayerPlayer::layerChanged);
  player->play();
  QVERIFY(player->playing());
  QCOMPARE(glyphs.fillLayer(), 0);
  QTRY_VERIFY_WITH_TIMEOUT(!player->playing(), 60000);
  // Every layer once, then all: the count of layers in layerChanged signals.
  QCOMPARE(changed.count(), player->layerCount());
  QCOMPARE(glyphs.fillLayer(), hf::widgets::kAllLayers);
}

bool FieldPanelTest::compare() {
  hf::app::FieldComparison* comparison = window_->comparison();
  QSignalSpy ready(comparison, &hf::app::FieldComparison::otherReady);
  comparison->compareAction()->trigger();
  if (!comparison->comparing()) return false;
  if (!comparison->other() && !ready.wait(kRunTimeoutMs)) return false;
  return comparison->other() != nullptr && comparison->toggleAction()->isEnabled();
}

void FieldPanelTest::angleMapIsZeroWhereTheFieldsAgree() {
  QVERIFY(compare());
  const hf::app::FieldComparison* comparison = window_->comparison();
  const auto& a = *comparison->result()->field;
  const auto& angles = comparison->angleMap().angles();
  QCOMPARE(angles.size(), a.vectors.size());
  int constrained = 0, compared = 0;
  for (std::size_t i = 0; i < angles.size(); ++i) {
    if (angles[i] == hf::widgets::kNoAngle) {
      QVERIFY(a.hops[i] < 0 || a.vectors[i].squaredNorm() == 0.0f);
      continue;
    }
    ++compared;
    QVERIFY(angles[i] >= 0.0f && angles[i] <= 180.0f);
    if (a.constrained[i] != 0) {
      ++constrained;
      QCOMPARE(angles[i], 0.0f);  // the Laplace solve keeps every constraint
    }
  }
  QVERIFY(constrained > 0);
  QVERIFY(compared > constrained);
  QVERIFY(comparison->angleMap().maxAngle() > 0.0);  // the fields do differ off the curves
  QVERIFY(comparison->angleMap().visible());
  // The slice lies inside the hair: a faint copy in the overlay shows it through the hair.
  QVERIFY(comparison->angleMap().seenThroughHair());
  QVERIFY(!comparison->angleMap().sliceAngles().empty());
  // The map lies on the layers panel's slice, which the glyphs now show too.
  QCOMPARE(window_->layersPanel()->glyphMode(), hf::widgets::GlyphMode::Slice);
  QCOMPARE(comparison->angleMap().sliceIndex(), window_->viewport()->fieldLayers().sliceIndex());
}

void FieldPanelTest::toggleSwitchesTheFieldAndHairShown() {
  QVERIFY(compare());
  hf::app::FieldComparison* comparison = window_->comparison();
  const auto a = comparison->result();
  const auto b = comparison->other();
  QCOMPARE(window_->viewport()->result(), a);
  comparison->toggleAction()->trigger();
  QVERIFY(comparison->showingOther());
  QCOMPARE(window_->viewport()->result(), b);
  QCOMPARE(window_->viewport()->result()->field, b->field);
  QVERIFY(b->field != a->field);
  QCOMPARE(window_->viewport()->result()->masters, b->masters);
  comparison->toggleAction()->trigger();
  QVERIFY(!comparison->showingOther());
  QCOMPARE(window_->viewport()->result(), a);
  // Turning the comparison off hides the map and brings A back.
  comparison->toggleAction()->trigger();
  comparison->compareAction()->trigger();
  QVERIFY(!comparison->comparing());
  QVERIFY(!comparison->angleMap().visible());
  QCOMPARE(window_->viewport()->result(), a);
}

enum class FakeMethod { Propagation, Laplace };
struct FakeDocument {
  struct {
    FakeMethod method = FakeMethod::Propagation;
  } field;
};
struct FakeDocumentWithoutMethod {
  struct {
    double sigma = 0.9;
  } field;
};

void FieldPanelTest::otherFieldMethodFlipsTheMethod() {
  // The pipeline route B takes once documents have field.method: each method to the other.
  const auto laplace = hf::app::withOtherFieldMethod(FakeDocument{});
  QVERIFY(laplace.has_value());
  QVERIFY(laplace->field.method == FakeMethod::Laplace);
  const auto back = hf::app::withOtherFieldMethod(*laplace);
  QVERIFY(back.has_value());
  QVERIFY(back->field.method == FakeMethod::Propagation);
  QVERIFY(!hf::app::withOtherFieldMethod(FakeDocumentWithoutMethod{}).has_value());
}

}  // namespace

HF_APP_TEST(FieldPanelTest);
#include "field_panel_test.moc"
