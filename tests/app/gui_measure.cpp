// SPDX-License-Identifier: GPL-3.0-or-later
// hf_gui_measure: the GUI's responsiveness figures in the README, measured on the real window.
//   1. Mouse release to updated frame: a straight stroke is drawn with real mouse events on the
//      Fig. 10 document (100 wisps x 100 strands); the clock runs from the release to the first
//      frame rendered with the new result. Repeated, each stroke undone afterwards.
//   2. Frame time while rotating the view with every layer on (head, scalp, regions, masters,
//      members, curves, constraints, glyphs, weak nodes, streamlines, colour bar).
// Usage (under X or xvfb-run): hf_gui_measure [document.json] [repeats] [frames]
#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "hf/constraints/curve_geometry.h"
#include "hf/widgets/hair_viewport.h"
#include "main_window.h"
#include "support/scalp_pixel.h"
#include "pipeline_runner.h"

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double mean(const std::vector<double>& v) {
  double sum = 0.0;
  for (const double x : v) sum += x;
  return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}

/// Waits until the runner is idle (at most 60 s).
bool settle(hf::app::MainWindow& window) {
  QElapsedTimer clock;
  clock.start();
  while (window.runner()->busy() && clock.elapsed() < 60000) QTest::qWait(5);
  QCoreApplication::processEvents();
  return !window.runner()->busy();
}

/// A pixel whose eye ray meets the scalp, near the projection of the scalp centroid.
QPoint scalpPixel(hf::app::MainWindow& window) {
  const hf::HeadModel& head = *window.lastResult()->head;
  const auto px = hf::test::scalpPixelNear(head, window.viewport()->camera(),
                                           head.scalpCentroid() + Eigen::Vector3d(0.02, 0.03, 0.03), 4);
  return px ? QPoint(px->x(), px->y()) : QPoint();
}

}  // namespace

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  const QString document = argc > 1 ? QString(argv[1]) : QString(HF_TEST_DATA_DIR "/styles/fig10_straight.json");
  const int repeats = argc > 2 ? std::max(1, atoi(argv[2])) : 5;
  const int frames = argc > 3 ? std::max(2, atoi(argv[3])) : 24;

  hf::app::MainWindow window;
  window.resize(1600, 1000);
  window.show();
  if (!QTest::qWaitForWindowExposed(&window) || !window.openDocument(document) || !settle(window) ||
      !window.lastResult()) {
    std::fprintf(stderr, "hf_gui_measure: could not open %s: %s\n", qPrintable(document), qPrintable(window.lastError()));
    return 1;
  }
  hf::widgets::HairViewport* viewport = window.viewport();
  const auto& result = *window.lastResult();
  std::printf("document: %s (%zu wisps, %zu strands, %zu nodes); viewport %dx%d\n", qPrintable(document),
              result.masters->strandCount(), result.masters->strandCount() + result.members->strandCount(),
              result.masters->pointCount() + result.members->pointCount(), viewport->width(), viewport->height());

  // 1. Mouse release to the first frame showing the regenerated hair.
  std::vector<double> strokeMs, computeMs;
  double lastFrameMs = 0.0;
  QObject::connect(viewport, &hf::widgets::HairViewport::frameRendered, [&](double ms) { lastFrameMs = ms; });
  for (int r = 0; r < repeats; ++r) {
    viewport->setTool(hf::widgets::Tool::Straight);
    const QPoint start = scalpPixel(window);
    const auto before = viewport->result();
    QTest::mousePress(viewport, Qt::LeftButton, Qt::NoModifier, start);
    for (int i = 1; i <= 24; ++i) QTest::mouseMove(viewport, start + QPoint(-4 * i + 3 * r, 9 * i));
    // Done at the first frame rendered once the viewport holds the new result.
    bool updated = false;
    const auto connection = QObject::connect(viewport, &hf::widgets::HairViewport::frameRendered,
                                             [&](double) { updated = updated || viewport->result() != before; });
    QElapsedTimer clock;
    clock.start();
    QTest::mouseRelease(viewport, Qt::LeftButton, Qt::NoModifier, start + QPoint(-96 + 3 * r, 216));
    while (!updated && clock.elapsed() < 60000) QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
    QObject::disconnect(connection);
    const double ms = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
    if (viewport->result() == before) {
      std::fprintf(stderr, "hf_gui_measure: the stroke did not regenerate (%s)\n", qPrintable(window.lastError()));
      return 1;
    }
    strokeMs.push_back(ms);
    if (r == 0 && !qEnvironmentVariableIsEmpty("HF_MEASURE_SHOTS")) {
      window.grab().save(qEnvironmentVariable("HF_MEASURE_SHOTS") + "/after_stroke.png");  // for looking at it
    }
    double compute = 0.0;
    for (const double s : viewport->result()->seconds) compute += s;
    if (r == 0) {
      std::printf("stages recomputed by a stroke:");
      for (int s = 0; s < hf::kStageCount; ++s) {
        if (viewport->result()->recomputed[static_cast<std::size_t>(s)]) {
          std::printf(" %s %.1f ms", hf::stageName(static_cast<hf::Stage>(s)), 1e3 * viewport->result()->seconds[static_cast<std::size_t>(s)]);
        }
      }
      std::printf("\n");
    }
    computeMs.push_back(1e3 * compute);
    window.undoStack()->undo();
    settle(window);
  }
  std::printf("release -> updated frame: median %.0f ms, mean %.0f ms over %d strokes "
              "(pipeline compute median %.1f ms; frame render %.0f ms)\n",
              median(strokeMs), mean(strokeMs), repeats, median(computeMs), lastFrameMs);

  // 2. Rotating with every layer on.
  viewport->setTool(hf::widgets::Tool::Navigate);
  auto& scene = viewport->scene();
  for (int l = 0; l < hf::widgets::kLayerCount; ++l) scene.setLayerVisible(static_cast<hf::widgets::Layer>(l), true);
  auto& layers = viewport->fieldLayers();
  layers.setSeedMode(hf::widgets::SeedMode::WispRoots);
  for (int l = 0; l < hf::widgets::kFieldLayerCount; ++l) layers.setLayerVisible(static_cast<hf::widgets::FieldLayer>(l), true);
  viewport->renderNow();  // builds every layer once
  std::vector<double> frameMs;
  vtkCamera* camera = scene.renderer()->GetActiveCamera();
  for (int f = 0; f < frames; ++f) {
    camera->Azimuth(360.0 / frames);
    QElapsedTimer clock;
    clock.start();
    viewport->renderNow();
    frameMs.push_back(static_cast<double>(clock.nsecsElapsed()) * 1e-6);
  }
  std::printf("rotating, all layers on: median %.0f ms per frame (%.1f fps), mean %.0f ms over %d frames\n",
              median(frameMs), 1000.0 / std::max(1e-9, median(frameMs)), mean(frameMs), frames);
  return 0;
}
