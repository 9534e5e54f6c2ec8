// SPDX-License-Identifier: GPL-3.0-or-later
// hf_field_shots: screenshots of the field panel of issue 11 on the real window, for looking at
// (no test depends on them). For every document, seen from the side: field glyphs and weak
// nodes on the middle x slice at several fill layers (layer_<k>.png, the newest layer in red)
// and all layers (layer_all.png), then the A/B comparison with the Laplace solve: the angle map (ab_angle.png) and field B shown
// (ab_fieldB.png).
// Usage (under X or xvfb-run): hf_field_shots OUTDIR document.json...
#include <QAction>
#include <QCheckBox>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QScreen>
#include <QScrollArea>
#include <QSignalSpy>
#include <QSlider>
#include <QSurfaceFormat>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>

#include <cstdio>

#include "field_comparison.h"
#include "hf/widgets/field_layers.h"
#include "hf/widgets/hair_scene.h"
#include "hf/widgets/hair_viewport.h"
#include "hf/widgets/layer_player.h"
#include "hf/widgets/layer_plot.h"
#include "hf/widgets/layers_panel.h"
#include "hf/widgets/statistics_panel.h"
#include "main_window.h"
#include "pipeline_runner.h"

namespace {

bool settle(hf::app::MainWindow& window) {
  QElapsedTimer clock;
  clock.start();
  while (window.runner()->busy() && clock.elapsed() < 120000) QTest::qWait(10);
  QTest::qWait(300);
  return !window.runner()->busy();
}

void shoot(const hf::app::MainWindow& window, const QDir& folder, const QString& name) {
  QTest::qWait(400);
  window.screen()->grabWindow(0).save(folder.filePath(name + ".png"));
  std::printf("%s\n", qPrintable(folder.filePath(name + ".png")));
}

template <class Widget>
Widget* child(hf::app::MainWindow& window, const char* name) {
  return window.layersPanel()->findChild<Widget*>(QString::fromLatin1(name));
}

void shootDocument(hf::app::MainWindow& window, const QString& path, const QDir& out) {
  if (!window.openPath(path) || !settle(window) || !window.lastResult()) {
    std::printf("skipped %s: %s\n", qPrintable(path), qPrintable(window.lastError()));
    return;
  }
  const QDir folder(out.filePath(QFileInfo(path).completeBaseName()));
  QDir().mkpath(folder.path());
  // Members off so the field shows; glyphs and weak nodes on a side (x) slice through the middle.
  child<QCheckBox>(window, "layer.members")->setChecked(false);
  child<QCheckBox>(window, "layer.masters")->setChecked(false);
  child<QSlider>(window, "head.opacity")->setValue(35);
  // The statistics scrolled to the layer plot.
  if (auto* scroll = qobject_cast<QScrollArea*>(
          window.findChild<QDockWidget*>(QStringLiteral("statisticsDock"))->widget())) {
    scroll->ensureWidgetVisible(window.statisticsPanel()->layerPlot(), 0, 120);
  }
  child<QCheckBox>(window, "field.glyphs")->setChecked(true);
  child<QCheckBox>(window, "field.weak")->setChecked(true);
  child<QCheckBox>(window, "field.colorbar")->setChecked(true);
  auto* mode = child<QComboBox>(window, "glyphs.mode");
  mode->setCurrentIndex(mode->findData(static_cast<int>(hf::widgets::GlyphMode::Slice)));
  child<QSlider>(window, "slice.position")->setValue(50);
  window.viewport()->setView("side");
  hf::widgets::LayerPlayer* player = window.layersPanel()->layerPlayer();
  const int last = player->layerCount() - 1;
  for (const int k : {0, 3, last / 3, 2 * last / 3}) {
    player->setLayer(k);
    shoot(window, folder, QStringLiteral("layer_%1").arg(k, 2, 10, QLatin1Char('0')));
  }
  player->setLayer(hf::widgets::kAllLayers);
  shoot(window, folder, QStringLiteral("layer_all"));
  // From the top, a horizontal (y) slice through the crown: the layers spread around the head.
  auto* axis = child<QComboBox>(window, "slice.axis");
  axis->setCurrentIndex(1);
  child<QSlider>(window, "slice.position")->setValue(70);
  window.viewport()->setView("top");
  for (const int k : {3, 6, 10}) {
    player->setLayer(k);
    shoot(window, folder, QStringLiteral("top_layer_%1").arg(k, 2, 10, QLatin1Char('0')));
  }
  player->setLayer(hf::widgets::kAllLayers);
  axis->setCurrentIndex(0);
  child<QSlider>(window, "slice.position")->setValue(50);
  window.viewport()->setView("side");

  hf::app::FieldComparison* comparison = window.comparison();
  QSignalSpy ready(comparison, &hf::app::FieldComparison::otherReady);
  comparison->compareAction()->setChecked(true);
  if (!comparison->other() && !ready.wait(120000)) {
    std::printf("no field B for %s\n", qPrintable(path));
    return;
  }
  shoot(window, folder, QStringLiteral("ab_angle"));
  comparison->toggleAction()->setChecked(true);
  shoot(window, folder, QStringLiteral("ab_fieldB"));
  // The hair of each field, from the front with the members.
  child<QCheckBox>(window, "layer.masters")->setChecked(true);
  child<QCheckBox>(window, "field.glyphs")->setChecked(false);
  window.viewport()->setView("front");
  shoot(window, folder, QStringLiteral("ab_hairB"));
  comparison->toggleAction()->setChecked(false);
  shoot(window, folder, QStringLiteral("ab_hairA"));
  comparison->toggleAction()->setChecked(false);
  comparison->compareAction()->setChecked(false);
  child<QCheckBox>(window, "layer.members")->setChecked(true);
  child<QCheckBox>(window, "layer.masters")->setChecked(true);
}

}  // namespace

int main(int argc, char* argv[]) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication application(argc, argv);
  QCoreApplication::setOrganizationName("HairFlowShots");
  if (argc < 3) {
    std::fprintf(stderr, "usage: hf_field_shots OUTDIR document.json...\n");
    return 2;
  }
  const QDir out(QString::fromLocal8Bit(argv[1]));
  QDir().mkpath(out.path());
  hf::app::MainWindow window;
  window.resize(1580, 980);
  window.show();
  if (!QTest::qWaitForWindowExposed(&window)) return 1;
  for (int i = 2; i < argc; ++i) shootDocument(window, QString::fromLocal8Bit(argv[i]), out);
  return 0;
}
