// SPDX-License-Identifier: GPL-3.0-or-later
// hf_gui_measure: the GUI's responsiveness figures in the README, measured on the real window.
//   1. Mouse release to updated frame: a straight stroke is drawn with real mouse events on the
//      Fig. 10 document (100 wisps x 100 strands); the clock runs from the release to the first
//      frame rendered with the new result. Repeated, each stroke undone afterwards.
//      Reported to the first frame with the new hair (the preview, one member in four) and to
//      the full frame that follows.
//   2. Frame time of full frames with every layer on (head, scalp, regions, masters, members,
//      curves, constraints, glyphs, weak nodes, streamlines, colour bar), turning the camera.
//   3. Frame time while rotating the view with the mouse, all layers on (the preview).
// Usage (under X or xvfb-run): hf_gui_measure [document.json] [repeats] [frames]
#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTest>
#include <QUndoStack>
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
  std::vector<double> strokeMs, previewMs, computeMs;
  double lastFrameMs = 0.0;
  QObject::connect(viewport, &hf::widgets::HairViewport::frameRendered, [&](double ms) { lastFrameMs = ms; });
  for (int r = 0; r < repeats; ++r) {
    viewport->setTool(hf::widgets::Tool::Straight);
    const QPoint start = scalpPixel(window);
    const auto before = viewport->result();
    QTest::mousePress(viewport, Qt::LeftButton, Qt::NoModifier, start);
    for (int i = 1; i <= 24; ++i) QTest::mouseMove(viewport, start + QPoint(-4 * i + 3 * r, 9 * i));
    // The first frame rendered once the viewport holds the new result is its preview (one
    // member in four); the full frame follows once nothing moved for a moment.
    bool updated = false;
    bool full = false;
    double previewAt = 0.0;
    QElapsedTimer clock;
    const auto connection = QObject::connect(viewport, &hf::widgets::HairViewport::frameRendered, [&](double) {
      if (viewport->result() == before) return;
      if (!updated) previewAt = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
      updated = true;
      full = !viewport->scene().preview();
    });
    clock.start();
    QTest::mouseRelease(viewport, Qt::LeftButton, Qt::NoModifier, start + QPoint(-96 + 3 * r, 216));
    while (!full && clock.elapsed() < 60000) QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
    QObject::disconnect(connection);
    const double ms = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
    previewMs.push_back(previewAt);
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
  std::printf("release -> first updated frame (preview): median %.0f ms, mean %.0f ms over %d strokes\n",
              median(previewMs), mean(previewMs), repeats);
  std::printf("release -> full updated frame: median %.0f ms, mean %.0f ms "
              "(pipeline compute median %.1f ms; full frame render %.0f ms)\n",
              median(strokeMs), mean(strokeMs), median(computeMs), lastFrameMs);

  // 2. Rotating with every layer on.
  viewport->setTool(hf::widgets::Tool::Navigate);
  auto& scene = viewport->scene();
  for (int l = 0; l < hf::widgets::kLayerCount; ++l) scene.setLayerVisible(static_cast<hf::widgets::Layer>(l), true);
  auto& layers = viewport->fieldLayers();
  layers.setSeedMode(hf::widgets::SeedMode::WispRoots);
  for (int l = 0; l < hf::widgets::kFieldLayerCount; ++l) layers.setLayerVisible(static_cast<hf::widgets::FieldLayer>(l), true);
  viewport->renderStill();  // builds every layer once
  std::vector<double> frameMs;
  vtkCamera* camera = scene.renderer()->GetActiveCamera();
  for (int f = 0; f < frames; ++f) {
    camera->Azimuth(360.0 / frames);
    QElapsedTimer clock;
    clock.start();
    viewport->renderStill();
    frameMs.push_back(static_cast<double>(clock.nsecsElapsed()) * 1e-6);
  }
  std::printf("still frames, all layers on: median %.0f ms per frame (%.1f fps), mean %.0f ms over %d frames\n",
              median(frameMs), 1000.0 / std::max(1e-9, median(frameMs)), mean(frameMs), frames);

  // 3. Rotating with the mouse, all layers on: the viewport draws its preview while the
  // trackball moves; the time of each frame is what the frameRendered signal reports.
  std::vector<double> dragMs;
  const auto dragConnection = QObject::connect(viewport, &hf::widgets::HairViewport::frameRendered,
                                               [&](double ms) { dragMs.push_back(ms); });
  const QPoint centre(viewport->width() / 2, viewport->height() / 2);
  QTest::mousePress(viewport, Qt::LeftButton, Qt::NoModifier, centre);
  dragMs.clear();
  for (int f = 1; f <= frames; ++f) {
    QTest::mouseMove(viewport, centre + QPoint(8 * f, 0));
    QCoreApplication::processEvents();
  }
  const std::vector<double> rotating = dragMs;
  QTest::mouseRelease(viewport, Qt::LeftButton, Qt::NoModifier, centre + QPoint(8 * frames, 0));
  QObject::disconnect(dragConnection);
  std::printf("rotating with the mouse, all layers on (preview): median %.0f ms per frame (%.1f fps) over %zu frames\n",
              median(rotating), 1000.0 / std::max(1e-9, median(rotating)), rotating.size());
  return 0;
}
