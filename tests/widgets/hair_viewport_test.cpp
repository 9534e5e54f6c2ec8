// SPDX-License-Identifier: GPL-3.0-or-later
// HairViewport tests drive a shown viewport with mouse events delivered through Qt's window
// system layer (so moves carry the held button, as real ones do). They need an X display (ctest
// runs under xvfb-run) and skip without one. The HairScene tests here cover what the viewport
// added to the scene (colouring, regions, curve highlight) and need no OpenGL context.

// Before QtTest: route QTest's widget mouse events through QWindow, so mouse moves carry the
// buttons held since QTest::mousePress instead of moving the system cursor.
#define QTEST_QPA_MOUSE_HANDLING

#include "hf/widgets/hair_viewport.h"

#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkActor2DCollection.h>
#include <vtkActorCollection.h>
#include <vtkCamera.h>
#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkDataSet.h>
#include <vtkIntArray.h>
#include <vtkLegendBoxActor.h>
#include <vtkLookupTable.h>
#include <vtkMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include <QApplication>
#include <QSurfaceFormat>
#include <QElapsedTimer>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <vector>
#include <numbers>

#include "hf/constraints/curve_geometry.h"
#include "hf/strands/edits.h"
#include "hf/widgets/virtual_display.h"
#include "qt_fixture.h"
#include "support/builders.h"
#include "widgets/tiny_result.h"

namespace {

using hf::widgets::Layer;
using hf::widgets::StrandColoring;
using hf::widgets::Tool;
using Viewport = hf::widgets::HairViewport;

constexpr double kRayTolerance = 1e-6;    // unit direction difference
constexpr double kOnSurface = 1e-6;       // metres
constexpr double kColourTolerance = 1.5 / 255.0;
constexpr int kWidth = 640;
constexpr int kHeight = 480;

Eigen::Vector3d toVector(const double* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

/// The 2D props of `renderer` shown now: legends and colour bars.
int visibleProps2D(vtkRenderer* renderer) {
  int count = 0;
  vtkActor2DCollection* props = renderer->GetActors2D();
  props->InitTraversal();
  while (vtkActor2D* prop = props->GetNextActor2D()) count += prop->GetVisibility();
  return count;
}

vtkLegendBoxActor* stopLegend(vtkRenderer* renderer) {
  vtkActor2DCollection* props = renderer->GetActors2D();
  props->InitTraversal();
  while (vtkActor2D* prop = props->GetNextActor2D()) {
    if (auto* legend = vtkLegendBoxActor::SafeDownCast(prop)) return legend;
  }
  return nullptr;
}

/// A small pipeline run (20 wisps of 5 strands from one falling curve), shared by the tests.
struct Fixture {
  hf::HairstyleDocument document;
  std::shared_ptr<const hf::PipelineResult> result;
};

const Fixture& pipelineFixture() {
  static const Fixture fixture = [] {
    Fixture f;
    f.document =
        hf::test::documentWith({hf::test::fallingCurve(*hf::test::mannequinHeadModel(), 0)}, 20, 5);
    hf::Pipeline pipeline;
    auto run = pipeline.run(f.document, hf::test::dataPath("styles"));
    if (run) f.result = std::make_shared<const hf::PipelineResult>(std::move(*run));
    return f;
  }();
  return fixture;
}

/// Every stroke (and ponytail circle) the viewport emits.
struct StrokeLog {
  struct Entry {
    hf::CurveType type;
    hf::Stroke stroke;
    std::optional<hf::Stroke> circle;
  };
  std::vector<Entry> entries;
  std::vector<QString> messages;

  explicit StrokeLog(Viewport& viewport) {
    QObject::connect(&viewport, &Viewport::strokeDrawn,
                     [this](hf::CurveType type, const hf::Stroke& stroke,
                            const std::optional<hf::Stroke>& circle) {
                       entries.push_back({type, stroke, circle});
                     });
    QObject::connect(&viewport, &Viewport::statusMessage,
                     [this](const QString& message) { messages.push_back(message); });
  }
};

class HairViewport : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!hf::widgets::hasReachableDisplay()) GTEST_SKIP() << "no X display";
    hf::test::application();
    const Fixture& fixture = pipelineFixture();
    ASSERT_NE(fixture.result, nullptr) << "the pipeline failed on the test document";
    result_ = fixture.result;
    viewport_ = std::make_unique<Viewport>();
    viewport_->resize(kWidth, kHeight);
    viewport_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(viewport_.get()));
    viewport_->showResult(result_, fixture.document);
    EXPECT_TRUE(viewport_->stillPending());  // a preview first
    viewport_->renderStill();
    ASSERT_EQ(viewport_->width(), kWidth);
    ASSERT_EQ(viewport_->height(), kHeight);
  }

  void TearDown() override { viewport_.reset(); }

  const hf::HeadModel& head() const { return *result_->head; }

  /// A pixel whose eye ray meets the scalp, near the projection of the scalp's centroid.
  QPoint scalpPixel() const {
    const hf::Camera camera = viewport_->camera();
    const Eigen::Vector2d aim = hf::projectToPixel(camera, head().scalpCentroid());
    std::optional<QPoint> best;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (int y = 10; y < kHeight - 10; y += 10) {
      for (int x = 10; x < kWidth - 10; x += 10) {
        const auto [origin, direction] = hf::pixelRay(camera, Eigen::Vector2d(x, y));
        if (!head().scalpRayHit(origin, direction)) continue;
        const double d = (Eigen::Vector2d(x, y) - aim).norm();
        if (d < bestDistance) {
          bestDistance = d;
          best = QPoint(x, y);
        }
      }
    }
    EXPECT_TRUE(best.has_value()) << "no pixel sees the scalp";
    return best.value_or(QPoint(kWidth / 2, kHeight / 4));
  }

  /// Presses at `points.front()`, moves through the rest and releases at the last point.
  void drag(const std::vector<QPoint>& points) {
    QTest::mousePress(viewport_.get(), Qt::LeftButton, Qt::NoModifier, points.front());
    for (std::size_t i = 1; i < points.size(); ++i) QTest::mouseMove(viewport_.get(), points[i]);
    QTest::mouseRelease(viewport_.get(), Qt::LeftButton, Qt::NoModifier, points.back());
  }

  /// `count` points from `start`, `step` apart.
  static std::vector<QPoint> line(QPoint start, QPoint step, int count) {
    std::vector<QPoint> points;
    for (int i = 0; i < count; ++i) points.push_back(start + i * step);
    return points;
  }

  void hideScene() {
    for (Layer layer : {Layer::Head, Layer::Scalp, Layer::Masters, Layer::Members, Layer::Curves}) {
      viewport_->scene().setLayerVisible(layer, false);
    }
  }

  /// The pixel nearest to where `camera()` sees `p`.
  QPoint pixelOf(const Eigen::Vector3d& p) const {
    const Eigen::Vector2d px = hf::projectToPixel(viewport_->camera(), p);
    return QPoint(static_cast<int>(std::lround(px.x())), static_cast<int>(std::lround(px.y())));
  }

  std::shared_ptr<const hf::PipelineResult> result_;
  std::unique_ptr<Viewport> viewport_;
};

/// A camera the tests can compare field by field.
void expectSameCamera(const hf::Camera& a, const hf::Camera& b) {
  EXPECT_NEAR((a.position - b.position).norm(), 0.0, kOnSurface);
  EXPECT_NEAR((a.focalPoint - b.focalPoint).norm(), 0.0, kOnSurface);
  EXPECT_NEAR((a.viewUp - b.viewUp).norm(), 0.0, kRayTolerance);
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
}

}  // namespace

// === Viewport

TEST_F(HairViewport, StraightStrokeFromTheScalpEmitsItsSamplesAndCamera) {
  StrokeLog log(*viewport_);
  viewport_->setTool(Tool::Straight);
  const QPoint start = scalpPixel();
  const auto points = line(start, QPoint(3, 9), 8);
  const hf::Camera before = viewport_->camera();
  drag(points);

  ASSERT_EQ(log.entries.size(), 1U);
  const auto& entry = log.entries.front();
  EXPECT_EQ(entry.type, hf::CurveType::Straight);
  EXPECT_FALSE(entry.circle.has_value());
  ASSERT_EQ(entry.stroke.points.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(entry.stroke.points[i], Eigen::Vector2d(points[i].x(), points[i].y()));
  }
  EXPECT_EQ(entry.stroke.camera, viewport_->camera());
  expectSameCamera(entry.stroke.camera, before);  // sketching never moved the camera
  EXPECT_EQ(entry.stroke.camera.width, kWidth);
  EXPECT_EQ(entry.stroke.camera.height, kHeight);

  const auto curve = hf::unprojectStroke(entry.stroke, head());
  ASSERT_TRUE(curve.has_value()) << curve.error().message;
  EXPECT_LT(head().closestScalpPoint(curve->front()).distance, kOnSurface);
  EXPECT_FALSE(viewport_->sketching());
}

TEST_F(HairViewport, StrokeIsDrawnOverTheSceneWhileTheButtonIsHeld) {
  viewport_->setTool(Tool::Curl);
  const QPoint start(kWidth / 4, kHeight / 2);
  QTest::mousePress(viewport_.get(), Qt::LeftButton, Qt::NoModifier, start);
  for (int i = 1; i <= 10; ++i) QTest::mouseMove(viewport_.get(), start + QPoint(10 * i, 0));
  EXPECT_TRUE(viewport_->sketching());
  const QImage frame = viewport_->grabFrame();
  // The middle of the stroke, in the curl curve's yellow.
  const QColor colour = frame.pixelColor(start.x() + 50, start.y());
  const auto yellow = hf::widgets::HairSceneStyle{}.curlCurve;
  EXPECT_NEAR(colour.redF(), yellow[0], 0.1);
  EXPECT_NEAR(colour.greenF(), yellow[1], 0.1);
  EXPECT_NEAR(colour.blueF(), yellow[2], 0.1);
  QTest::mouseRelease(viewport_.get(), Qt::LeftButton, Qt::NoModifier, start + QPoint(100, 0));
  // Released, it waits for its result, paler: halfway to white.
  EXPECT_TRUE(viewport_->strokePending());
  const QColor waiting = viewport_->grabFrame().pixelColor(start.x() + 50, start.y());
  EXPECT_NEAR(waiting.redF(), 0.5 + 0.5 * yellow[0], 0.1);
  EXPECT_NEAR(waiting.greenF(), 0.5 + 0.5 * yellow[1], 0.1);
  EXPECT_NEAR(waiting.blueF(), 0.5 + 0.5 * yellow[2], 0.1);
  // Refused (or its run failed): erased.
  viewport_->clearPendingStroke();
  EXPECT_FALSE(viewport_->strokePending());
  const QColor after = viewport_->grabFrame().pixelColor(start.x() + 50, start.y());
  EXPECT_GT(std::abs(after.blueF() - waiting.blueF()) + std::abs(after.redF() - waiting.redF()),
            0.1);
}

TEST_F(HairViewport, APendingStrokeIsErasedByTheNextResult) {
  viewport_->setTool(Tool::Straight);
  const QPoint start = scalpPixel();
  drag({start, start + QPoint(-10, 20), start + QPoint(-20, 40)});
  EXPECT_TRUE(viewport_->strokePending());
  viewport_->showResult(result_, pipelineFixture().document);
  EXPECT_FALSE(viewport_->strokePending());
  // A stroke being drawn is not a pending one: a result arriving meanwhile leaves it.
  QTest::mousePress(viewport_.get(), Qt::LeftButton, Qt::NoModifier, start);
  QTest::mouseMove(viewport_.get(), start + QPoint(0, 30));
  viewport_->showResult(result_, pipelineFixture().document);
  EXPECT_TRUE(viewport_->sketching());
  QTest::mouseRelease(viewport_.get(), Qt::LeftButton, Qt::NoModifier, start + QPoint(0, 40));
  EXPECT_TRUE(viewport_->strokePending());
  viewport_->cancelSketch();
  EXPECT_FALSE(viewport_->strokePending());
}

TEST_F(HairViewport, ClickWithoutDraggingIsIgnored) {
  StrokeLog log(*viewport_);
  viewport_->setTool(Tool::Straight);
  const QPoint start = scalpPixel();
  drag({start, start});
  EXPECT_TRUE(log.entries.empty());
  ASSERT_FALSE(log.messages.empty());
  EXPECT_TRUE(log.messages.back().contains("ignored"));
}

TEST_F(HairViewport, PonytailNeedsTheCircleThenTheTail) {
  StrokeLog log(*viewport_);
  viewport_->setTool(Tool::Ponytail);
  const QPoint centre = scalpPixel();
  std::vector<QPoint> circle;
  for (int i = 0; i < 12; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 12.0;
    circle.push_back(centre + QPoint(static_cast<int>(std::lround(20.0 * std::cos(a))),
                                     static_cast<int>(std::lround(12.0 * std::sin(a)))));
  }
  drag(circle);
  EXPECT_TRUE(log.entries.empty());
  EXPECT_TRUE(viewport_->ponytailPending());
  ASSERT_FALSE(log.messages.empty());
  EXPECT_TRUE(log.messages.back().contains("tail"));

  const auto tail = line(centre, QPoint(0, 10), 6);
  drag(tail);
  ASSERT_EQ(log.entries.size(), 1U);
  const auto& entry = log.entries.front();
  EXPECT_EQ(entry.type, hf::CurveType::Ponytail);
  EXPECT_EQ(entry.stroke.points.size(), tail.size());
  ASSERT_TRUE(entry.circle.has_value());
  EXPECT_EQ(entry.circle->points.size(), circle.size());
  EXPECT_EQ(entry.circle->points.front(), Eigen::Vector2d(circle.front().x(), circle.front().y()));
  EXPECT_EQ(entry.circle->camera, entry.stroke.camera);
  EXPECT_TRUE(hf::projectStrokeOnScalp(*entry.circle, head()).has_value());
  EXPECT_FALSE(viewport_->ponytailPending());
}

TEST_F(HairViewport, EscapeOrAnotherToolCancelsAHalfDrawnPonytail) {
  StrokeLog log(*viewport_);
  viewport_->setTool(Tool::Ponytail);
  const QPoint centre = scalpPixel();
  const std::vector<QPoint> circle{centre + QPoint(-15, 0), centre + QPoint(0, -10),
                                   centre + QPoint(15, 0), centre + QPoint(0, 10)};
  drag(circle);
  ASSERT_TRUE(viewport_->ponytailPending());
  QTest::keyClick(viewport_.get(), Qt::Key_Escape);
  EXPECT_FALSE(viewport_->ponytailPending());
  drag(circle);  // a circle again, not a tail
  EXPECT_TRUE(log.entries.empty());
  ASSERT_TRUE(viewport_->ponytailPending());
  viewport_->setTool(Tool::Straight);
  EXPECT_FALSE(viewport_->ponytailPending());
  viewport_->setTool(Tool::Ponytail);
  drag(line(centre, QPoint(0, 10), 6));
  EXPECT_TRUE(log.entries.empty());
  EXPECT_TRUE(viewport_->ponytailPending());
}

TEST_F(HairViewport, LeftDragTurnsTheCameraOnlyInNavigate) {
  const hf::Camera before = viewport_->camera();
  viewport_->setTool(Tool::Probe);
  drag(line(QPoint(200, 200), QPoint(20, 5), 6));
  expectSameCamera(viewport_->camera(), before);
  viewport_->setTool(Tool::Navigate);
  drag(line(QPoint(200, 200), QPoint(20, 5), 6));
  EXPECT_GT((viewport_->camera().position - before.position).norm(), 1e-3);
}

TEST_F(HairViewport, CameraMatchesVtkDisplayToWorld) {
  vtkRenderer* renderer = viewport_->scene().renderer();
  renderer->GetActiveCamera()->Azimuth(35.0);
  renderer->GetActiveCamera()->Elevation(20.0);  // leaves view up oblique to the direction
  viewport_->renderNow();
  const hf::Camera camera = viewport_->camera();
  const int* size = renderer->GetSize();
  ASSERT_EQ(size[0], kWidth);
  ASSERT_EQ(size[1], kHeight);
  for (const Eigen::Vector2d& px : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(123.0, 401.0),
                                   Eigen::Vector2d(600.5, 37.25)}) {
    SCOPED_TRACE(testing::Message() << "pixel " << px.transpose());
    renderer->SetDisplayPoint(px.x(), size[1] - px.y(), 0.0);
    renderer->DisplayToWorld();
    double world[4];
    renderer->GetWorldPoint(world);
    const Eigen::Vector3d onNearPlane = Eigen::Vector3d(world[0], world[1], world[2]) / world[3];
    const Eigen::Vector3d vtkDirection = (onNearPlane - camera.position).normalized();
    const auto [origin, direction] = hf::pixelRay(camera, px);
    EXPECT_NEAR((origin - camera.position).norm(), 0.0, kOnSurface);
    EXPECT_NEAR((direction - vtkDirection).norm(), 0.0, kRayTolerance);
  }
}

TEST_F(HairViewport, ProbeReportsTheNodeUnderThePointer) {
  const hf::VectorField& field = *result_->field;
  std::optional<std::size_t> constrained, filled;
  for (std::size_t i = 0; i < field.hops.size(); ++i) {
    if (!constrained && field.constrained[i] != 0) constrained = i;
    if (!filled && field.hops[i] == 3) filled = i;
  }
  ASSERT_TRUE(constrained && filled);
  hideScene();  // nothing to hit: the probe uses the plane through the focal point
  std::vector<hf::FieldProbe> probes;
  QObject::connect(viewport_.get(), &Viewport::probed,
                   [&](const hf::FieldProbe& probe) { probes.push_back(probe); });
  viewport_->setTool(Tool::Probe);
  const auto sampling = pipelineFixture().document.field.sampling;
  for (const std::size_t node : {*constrained, *filled}) {
    SCOPED_TRACE(testing::Message() << "node " << node);
    const auto ijk = field.grid.ijk(static_cast<std::int64_t>(node));
    const Eigen::Vector3d p = field.grid.position(ijk[0], ijk[1], ijk[2]);
    // Slide the camera so the node is on the focal plane.
    vtkCamera* vtk = viewport_->scene().renderer()->GetActiveCamera();
    const Eigen::Vector3d shift = p - toVector(vtk->GetFocalPoint());
    const Eigen::Vector3d position = toVector(vtk->GetPosition()) + shift;
    vtk->SetFocalPoint(p.data());
    vtk->SetPosition(position.data());
    viewport_->renderNow();

    probes.clear();
    QTest::mouseClick(viewport_.get(), Qt::LeftButton, Qt::NoModifier, pixelOf(p));
    ASSERT_EQ(probes.size(), 1U);
    const hf::FieldProbe& probe = probes.front();
    const hf::FieldProbe expected = hf::probeField(field, probe.position, sampling);
    EXPECT_TRUE(probe.insideGrid);
    EXPECT_EQ(probe.node, static_cast<std::int64_t>(node));
    EXPECT_EQ(probe.hops, field.hops[node]);
    EXPECT_EQ(probe.constrained, field.constrained[node] != 0);
    EXPECT_EQ(probe.curve, field.curve[node]);
    EXPECT_EQ(probe.node, expected.node);
    EXPECT_NEAR((probe.vector - expected.vector).norm(), 0.0, 1e-12);
  }
}

TEST_F(HairViewport, ProbeOnTheHeadReadsTheFieldAtTheSurface) {
  viewport_->scene().setLayerVisible(Layer::Members, false);
  viewport_->scene().setLayerVisible(Layer::Masters, false);
  viewport_->scene().setLayerVisible(Layer::Curves, false);
  viewport_->renderNow();
  const hf::Camera camera = viewport_->camera();
  const QPoint px(kWidth / 2, kHeight / 2);
  const auto [origin, direction] = hf::pixelRay(camera, Eigen::Vector2d(px.x(), px.y()));
  const auto hit = head().headRayHit(origin, direction);
  ASSERT_TRUE(hit.has_value());
  const hf::FieldProbe probe = viewport_->probeAt(px);
  EXPECT_LT((probe.position - hit->point).norm(), 1e-3);  // the mesh VTK draws is in floats
  const hf::FieldProbe expected =
      hf::probeField(*result_->field, probe.position, pipelineFixture().document.field.sampling);
  EXPECT_EQ(probe.node, expected.node);
  EXPECT_EQ(probe.hops, expected.hops);
}

TEST_F(HairViewport, PickReportsTheStrandUnderThePointer) {
  const hf::StrandSet& masters = *result_->masters;
  const hf::StrandSet& members = *result_->members;
  const hf::StrandSet all = result_->allStrands();
  const Eigen::Vector3d eye = viewport_->camera().position;
  // The strand whose middle node is nearest the eye, so nothing else is in front of it.
  auto nearest = [&](const hf::StrandSet& set) {
    std::size_t best = 0;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < set.strandCount(); ++i) {
      const double d = (set.begin(i)[set.size(i) / 2] - eye).norm();
      if (d < bestDistance) {
        bestDistance = d;
        best = i;
      }
    }
    return best;
  };
  std::vector<hf::widgets::StrandReport> reports;
  QObject::connect(viewport_.get(), &Viewport::strandPicked,
                   [&](const hf::widgets::StrandReport& report) { reports.push_back(report); });
  viewport_->setTool(Tool::Pick);

  viewport_->scene().setLayerVisible(Layer::Members, false);
  // Among the masters, the one nearest the eye whose middle node no other master's node is drawn
  // within 8 pixels of (hair seeded at every curve's root can cross in front of the nearest one).
  auto clear = [&](std::size_t i) {
    const QPoint at = pixelOf(masters.begin(i)[masters.size(i) / 2]);
    for (std::size_t o = 0; o < masters.strandCount(); ++o) {
      if (o == i) continue;
      for (std::size_t k = 0; k < masters.size(o); ++k) {
        if ((pixelOf(masters.begin(o)[k]) - at).manhattanLength() < 8) return false;
      }
    }
    return true;
  };
  std::vector<std::size_t> order(masters.strandCount());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return (masters.begin(a)[masters.size(a) / 2] - eye).norm() < (masters.begin(b)[masters.size(b) / 2] - eye).norm();
  });
  const auto found = std::find_if(order.begin(), order.end(), clear);
  ASSERT_NE(found, order.end());
  const std::size_t m = *found;
  QTest::mouseClick(viewport_.get(), Qt::LeftButton, Qt::NoModifier,
                    pixelOf(masters.begin(m)[masters.size(m) / 2]));
  ASSERT_EQ(reports.size(), 1U);
  EXPECT_TRUE(reports[0].master);
  EXPECT_EQ(reports[0].strand, m);
  EXPECT_EQ(reports[0].wisp, masters.wisp[m]);
  EXPECT_EQ(reports[0].nodes, masters.size(m));
  EXPECT_EQ(reports[0].stop, masters.stop[m]);

  viewport_->scene().setLayerVisible(Layer::Members, true);
  viewport_->scene().setLayerVisible(Layer::Masters, false);
  const std::size_t j = nearest(members);
  QTest::mouseClick(viewport_.get(), Qt::LeftButton, Qt::NoModifier,
                    pixelOf(members.begin(j)[members.size(j) / 2]));
  ASSERT_EQ(reports.size(), 2U);
  const auto& member = reports[1];
  EXPECT_FALSE(member.master);
  ASSERT_GE(member.strand, masters.strandCount());
  ASSERT_LT(member.strand, all.strandCount());
  // Another member may pass through the same pixel; the report must describe the one it names.
  EXPECT_EQ(member.wisp, all.wisp[member.strand]);
  EXPECT_EQ(member.nodes, all.size(member.strand));
  EXPECT_EQ(all.master[member.strand], 0);

  // Empty background: no report, a status message instead.
  std::vector<QString> messages;
  QObject::connect(viewport_.get(), &Viewport::statusMessage,
                   [&](const QString& message) { messages.push_back(message); });
  QTest::mouseClick(viewport_.get(), Qt::LeftButton, Qt::NoModifier, QPoint(5, 5));
  EXPECT_EQ(reports.size(), 2U);
  EXPECT_EQ(messages.size(), 1U);
}

TEST_F(HairViewport, ColoringAndLayerTogglesChangeTheActors) {
  hf::widgets::HairScene& scene = viewport_->scene();
  vtkMapper* masters = scene.mastersActor()->GetMapper();
  vtkMapper* members = scene.membersActor()->GetMapper();
  viewport_->setStrandColoring(StrandColoring::StopReason);
  EXPECT_EQ(viewport_->strandColoring(), StrandColoring::StopReason);
  for (vtkMapper* mapper : {masters, members}) {
    EXPECT_TRUE(mapper->GetScalarVisibility());
    EXPECT_EQ(mapper->GetScalarMode(), VTK_SCALAR_MODE_USE_CELL_FIELD_DATA);
    EXPECT_STREQ(mapper->GetArrayName(), "stop");
  }
  viewport_->setStrandColoring(StrandColoring::Parameter);
  EXPECT_EQ(members->GetScalarMode(), VTK_SCALAR_MODE_USE_POINT_FIELD_DATA);
  EXPECT_STREQ(members->GetArrayName(), "s");
  viewport_->setStrandColoring(StrandColoring::Wisp);
  EXPECT_FALSE(masters->GetScalarVisibility());
  EXPECT_STREQ(members->GetArrayName(), "colours");

  ASSERT_EQ(scene.actorCount(Layer::Regions), 1);
  EXPECT_FALSE(scene.layerVisible(Layer::Regions));
  scene.setLayerVisible(Layer::Regions, true);
  viewport_->renderNow();
  EXPECT_TRUE(scene.layerVisible(Layer::Regions));
  // A new result keeps the colouring and the layer switches.
  viewport_->setStrandColoring(StrandColoring::WispFalseColor);
  viewport_->showResult(result_, pipelineFixture().document);
  EXPECT_EQ(scene.strandColoring(), StrandColoring::WispFalseColor);
  EXPECT_STREQ(scene.membersActor()->GetMapper()->GetArrayName(), "wispColours");
  EXPECT_TRUE(scene.layerVisible(Layer::Regions));

  viewport_->highlightCurve(0);
  EXPECT_EQ(scene.highlightedCurve(), 0);
  viewport_->setCurveHidden(0, true);
  for (vtkActor* actor : scene.curveActors(0)) EXPECT_FALSE(actor->GetVisibility());
}

TEST_F(HairViewport, EveryRenderReportsItsFrameTime) {
  std::vector<double> frames;
  QObject::connect(viewport_.get(), &Viewport::frameRendered,
                   [&](double milliseconds) { frames.push_back(milliseconds); });
  viewport_->renderNow();
  viewport_->renderNow();
  ASSERT_GE(frames.size(), 2U);
  for (const double ms : frames) {
    EXPECT_GT(ms, 0.0);
    EXPECT_LT(ms, 60000.0);
  }
}

TEST_F(HairViewport, GrabFrameIsTheRenderedView) {
  const QImage frame = viewport_->grabFrame();
  ASSERT_FALSE(frame.isNull());
  const double ratio = viewport_->devicePixelRatioF();
  EXPECT_EQ(frame.width(), static_cast<int>(std::lround(kWidth * ratio)));
  EXPECT_EQ(frame.height(), static_cast<int>(std::lround(kHeight * ratio)));
  // The head is drawn in the middle, the background gradient at the corner.
  const QColor corner = frame.pixelColor(2, 2);
  const QColor middle = frame.pixelColor(frame.width() / 2, frame.height() / 2);
  EXPECT_EQ(corner.alpha(), 255);
  EXPECT_GT(std::abs(corner.redF() - middle.redF()) + std::abs(corner.blueF() - middle.blueF()),
            0.1);
}

// === Scene additions (no OpenGL)

// === Selection and edit tools

namespace {

/// Every selection change, edit stroke, regenerate stroke, drag and message the viewport emits.
struct EditLog {
  std::vector<std::vector<std::int32_t>> selections;
  std::vector<std::pair<hf::EditType, hf::Stroke>> edits;
  std::vector<hf::Stroke> regenerates;
  struct Drag {
    std::int32_t wisp;
    std::int32_t node;
    Eigen::Vector3d translation;
  };
  std::vector<Drag> drags;
  std::vector<QString> messages;

  explicit EditLog(Viewport& viewport) {
    QObject::connect(
        &viewport, &Viewport::selectionChanged,
        [this](const std::vector<std::int32_t>& wisps) { selections.push_back(wisps); });
    QObject::connect(&viewport, &Viewport::editStrokeDrawn,
                     [this](hf::EditType type, const hf::Stroke& stroke) {
                       edits.emplace_back(type, stroke);
                     });
    QObject::connect(&viewport, &Viewport::regenerateStrokeDrawn,
                     [this](const hf::Stroke& stroke) { regenerates.push_back(stroke); });
    QObject::connect(&viewport, &Viewport::dragFinished,
                     [this](std::int32_t wisp, std::int32_t node, const Eigen::Vector3d& v) {
                       drags.push_back({wisp, node, v});
                     });
    QObject::connect(&viewport, &Viewport::statusMessage,
                     [this](const QString& message) { messages.push_back(message); });
  }
};

const QString kSelectFirst = QStringLiteral("Select wisps first (Pick or Lasso)");

/// A closed polygon of `count` pixels around `centre`.
std::vector<QPoint> circleAround(const Eigen::Vector2d& centre, double radius, int count = 16) {
  std::vector<QPoint> points;
  for (int i = 0; i <= count; ++i) {
    const double a = 2.0 * std::numbers::pi * i / count;
    points.emplace_back(static_cast<int>(std::lround(centre.x() + radius * std::cos(a))),
                        static_cast<int>(std::lround(centre.y() + radius * std::sin(a))));
  }
  return points;
}

/// Where the eye ray through `px` meets the plane through `p` facing the camera.
Eigen::Vector3d onViewPlane(const hf::Camera& camera, const QPoint& px, const Eigen::Vector3d& p) {
  const auto [origin, direction] = hf::pixelRay(camera, Eigen::Vector2d(px.x(), px.y()));
  const Eigen::Vector3d forward = (camera.focalPoint - camera.position).normalized();
  return origin + direction * ((p - origin).dot(forward) / direction.dot(forward));
}

}  // namespace

TEST_F(HairViewport, PickSelectsShiftPickAddsCtrlPickToggles) {
  EditLog log(*viewport_);
  const hf::StrandSet& masters = *result_->masters;
  const Eigen::Vector3d eye = viewport_->camera().position;
  // Masters by the distance of their middle node to the eye: the nearest are not hidden.
  std::vector<std::size_t> order(masters.strandCount());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto middle = [&](std::size_t i) { return masters.begin(i)[masters.size(i) / 2]; };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return (middle(a) - eye).norm() < (middle(b) - eye).norm();
  });
  viewport_->scene().setLayerVisible(Layer::Members, false);
  viewport_->setTool(Tool::Pick);
  std::vector<hf::widgets::StrandReport> reports;
  QObject::connect(viewport_.get(), &Viewport::strandPicked,
                   [&](const hf::widgets::StrandReport& report) { reports.push_back(report); });

  QTest::mouseClick(viewport_.get(), Qt::LeftButton, Qt::NoModifier, pixelOf(middle(order[0])));
  ASSERT_EQ(reports.size(), 1U);
  const std::int32_t first = reports[0].wisp;
  EXPECT_EQ(viewport_->selection(), std::vector<std::int32_t>{first});
  ASSERT_EQ(log.selections.size(), 1U);
  EXPECT_EQ(log.selections[0], std::vector<std::int32_t>{first});
  EXPECT_EQ(viewport_->scene().selectedWisps(), std::vector<std::int32_t>{first});
  EXPECT_NE(viewport_->scene().selectedMastersActor(), nullptr);

  // Shift adds a master of another wisp (the nearest whose middle is elsewhere on screen).
  std::optional<std::int32_t> second;
  for (std::size_t k = 1; k < order.size() && !second; ++k) {
    const QPoint px = pixelOf(middle(order[k]));
    if ((px - pixelOf(middle(order[0]))).manhattanLength() < 12) continue;
    QTest::mouseClick(viewport_.get(), Qt::LeftButton, Qt::ShiftModifier, px);
    if (reports.size() == 2 && reports.back().wisp != first) second = reports.back().wisp;
    if (reports.size() >= 2) break;
  }
  ASSERT_TRUE(second.has_value());
  std::vector<std::int32_t> both{first, *second};
  std::sort(both.begin(), both.end());
  EXPECT_EQ(viewport_->selection(), both);

  // Ctrl toggles the first one off, then on again.
  QTest::mouseClick(viewport_.get(), Qt::LeftButton, Qt::ControlModifier,
                    pixelOf(middle(order[0])));
  EXPECT_EQ(viewport_->selection(), std::vector<std::int32_t>{*second});
  QTest::mouseClick(viewport_.get(), Qt::LeftButton, Qt::ControlModifier,
                    pixelOf(middle(order[0])));
  EXPECT_EQ(viewport_->selection(), both);
  // A plain click replaces the selection; a plain click on nothing clears it.
  QTest::mouseClick(viewport_.get(), Qt::LeftButton, Qt::NoModifier, pixelOf(middle(order[0])));
  EXPECT_EQ(viewport_->selection(), std::vector<std::int32_t>{first});
  QTest::mouseClick(viewport_.get(), Qt::LeftButton, Qt::NoModifier, QPoint(5, 5));
  EXPECT_TRUE(viewport_->selection().empty());
  EXPECT_EQ(viewport_->scene().selectedMastersActor(), nullptr);
}

TEST_F(HairViewport, LassoSelectsTheMastersWithANodeInside) {
  EditLog log(*viewport_);
  const hf::StrandSet& masters = *result_->masters;
  const hf::Camera camera = viewport_->camera();
  // The master tip farthest on screen from every other master's nodes, and that distance.
  std::vector<std::vector<Eigen::Vector2d>> projected(masters.strandCount());
  for (std::size_t i = 0; i < masters.strandCount(); ++i) {
    for (std::size_t k = 0; k < masters.size(i); ++k) {
      projected[i].push_back(hf::projectToPixel(camera, masters.begin(i)[k]));
    }
  }
  auto clearance = [&](std::size_t i) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < projected.size(); ++j) {
      if (masters.wisp[j] == masters.wisp[i]) continue;
      for (const auto& p : projected[j]) {
        nearest = std::min(nearest, (p - projected[i].back()).norm());
      }
    }
    return nearest;
  };
  std::vector<std::size_t> order(masters.strandCount());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return clearance(a) > clearance(b); });
  const std::size_t a = order[0];
  const std::size_t b = order[1];
  ASSERT_GT(clearance(b), 6.0) << "no master tip stands alone on screen";
  const double radius = std::min(clearance(b) / 2.0, 10.0);

  viewport_->setTool(Tool::Lasso);
  drag(circleAround(projected[a].back(), radius));
  EXPECT_FALSE(viewport_->sketching());
  EXPECT_EQ(viewport_->selection(), std::vector<std::int32_t>{masters.wisp[a]});
  ASSERT_EQ(log.selections.size(), 1U);

  // Shift adds the second; Ctrl removes the first.
  const auto lassoB = circleAround(projected[b].back(), radius);
  QTest::mousePress(viewport_.get(), Qt::LeftButton, Qt::ShiftModifier, lassoB.front());
  for (const QPoint& p : lassoB) QTest::mouseMove(viewport_.get(), p);
  QTest::mouseRelease(viewport_.get(), Qt::LeftButton, Qt::ShiftModifier, lassoB.back());
  std::vector<std::int32_t> both{masters.wisp[a], masters.wisp[b]};
  std::sort(both.begin(), both.end());
  EXPECT_EQ(viewport_->selection(), both);

  const auto lassoA = circleAround(projected[a].back(), radius);
  QTest::mousePress(viewport_.get(), Qt::LeftButton, Qt::ControlModifier, lassoA.front());
  for (const QPoint& p : lassoA) QTest::mouseMove(viewport_.get(), p);
  QTest::mouseRelease(viewport_.get(), Qt::LeftButton, Qt::ControlModifier, lassoA.back());
  EXPECT_EQ(viewport_->selection(), std::vector<std::int32_t>{masters.wisp[b]});

  // A lasso around empty background replaces the selection with nothing.
  drag(circleAround(Eigen::Vector2d(20.0, 20.0), 10.0));
  EXPECT_TRUE(viewport_->selection().empty());
}

TEST_F(HairViewport, EditToolsNeedASelection) {
  EditLog log(*viewport_);
  for (Tool tool : {Tool::Cut, Tool::CurlEdit, Tool::Regenerate}) {
    viewport_->setTool(tool);
    log.messages.clear();
    drag(line(scalpPixel(), QPoint(4, 6), 6));
    EXPECT_FALSE(viewport_->sketching());
    ASSERT_FALSE(log.messages.empty());
    EXPECT_EQ(log.messages.front(), kSelectFirst);
  }
  EXPECT_TRUE(log.edits.empty());
  EXPECT_TRUE(log.regenerates.empty());
}

TEST_F(HairViewport, CutAndCurlToolsEmitTheirStrokeAndCamera) {
  EditLog log(*viewport_);
  viewport_->setSelection({0, 2, 2, 5});
  EXPECT_EQ(viewport_->selection(), (std::vector<std::int32_t>{0, 2, 5}));
  viewport_->setTool(Tool::Cut);
  const auto cut = line(QPoint(kWidth / 3, kHeight / 2), QPoint(12, 1), 10);
  drag(cut);
  viewport_->setTool(Tool::CurlEdit);
  std::vector<QPoint> wavy;
  for (int i = 0; i < 12; ++i) {
    wavy.emplace_back(kWidth / 2 + static_cast<int>(std::lround(6.0 * std::sin(i))),
                      kHeight / 4 + 10 * i);
  }
  drag(wavy);

  ASSERT_EQ(log.edits.size(), 2U);
  EXPECT_EQ(log.edits[0].first, hf::EditType::Cut);
  EXPECT_EQ(log.edits[1].first, hf::EditType::Curl);
  for (std::size_t e = 0; e < 2; ++e) {
    const auto& points = e == 0 ? cut : wavy;
    const hf::Stroke& stroke = log.edits[e].second;
    EXPECT_EQ(stroke.camera, viewport_->camera());
    ASSERT_EQ(stroke.points.size(), points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      EXPECT_EQ(stroke.points[i], Eigen::Vector2d(points[i].x(), points[i].y()));
    }
  }
  // The cutting stroke makes a cut plane.
  EXPECT_TRUE(hf::cutPlaneOf(log.edits[0].second).has_value());
  EXPECT_EQ(viewport_->selection(), (std::vector<std::int32_t>{0, 2, 5}));  // untouched
}

// Issue 9 leftover (issue 10): edit strokes are checked where they are drawn, as curve strokes
// are: a click-sized cut or curl stroke, or a cut that crosses none of the selected masters, is
// refused in one line and adds no edit.
TEST_F(HairViewport, EditStrokesOfAClickOrCuttingNothingAreRefusedInOneLine) {
  EditLog log(*viewport_);
  std::vector<QString> refusals;
  QObject::connect(viewport_.get(), &Viewport::strokeRefused,
                   [&refusals](const QString& message) { refusals.push_back(message); });
  const hf::StrandSet& masters = *result_->masters;
  std::vector<std::int32_t> all(masters.wisp.begin(), masters.wisp.end());
  viewport_->setSelection(all);
  const std::size_t selected = viewport_->selection().size();
  ASSERT_GT(selected, 0U);

  // A click that slipped three pixels: 2.8 px long.
  const auto click = line(QPoint(kWidth / 2, kHeight / 2), QPoint(1, 1), 3);
  viewport_->setTool(Tool::Cut);
  drag(click);
  viewport_->setTool(Tool::CurlEdit);
  drag(click);
  ASSERT_EQ(refusals.size(), 2U);
  EXPECT_EQ(refusals[0], QStringLiteral("Edit not added: cut stroke: 2.8 px long, draw at least 8 px"));
  EXPECT_EQ(refusals[1], QStringLiteral("Edit not added: curl stroke: 2.8 px long, draw at least 8 px"));

  // A cut along the top edge of the view, far from every master.
  viewport_->setTool(Tool::Cut);
  drag(line(QPoint(6, 4), QPoint(10, 0), 6));
  ASSERT_EQ(refusals.size(), 3U);
  EXPECT_EQ(refusals[2], QStringLiteral("Edit not added: cut stroke: crosses no selected master (%1 selected); "
                                        "draw across one")
                             .arg(selected));
  EXPECT_TRUE(log.edits.empty());
  EXPECT_FALSE(viewport_->sketching());

  // Across the middle of the longest master: accepted and emitted.
  std::size_t longest = 0;
  for (std::size_t i = 0; i < masters.strandCount(); ++i) {
    if (masters.size(i) > masters.size(longest)) longest = i;
  }
  ASSERT_GE(masters.size(longest), 3U);
  const hf::Camera camera = viewport_->camera();
  const std::size_t mid = masters.size(longest) / 2;
  const Eigen::Vector2d a = hf::projectToPixel(camera, masters.begin(longest)[mid - 1]);
  const Eigen::Vector2d b = hf::projectToPixel(camera, masters.begin(longest)[mid + 1]);
  const Eigen::Vector2d across = Eigen::Vector2d(b.y() - a.y(), a.x() - b.x()).normalized();
  const Eigen::Vector2d centre = hf::projectToPixel(camera, masters.begin(longest)[mid]);
  std::vector<QPoint> cut;
  for (int i = -5; i <= 5; ++i) {
    const Eigen::Vector2d p = centre + 4.0 * i * across;
    cut.emplace_back(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
  }
  drag(cut);
  EXPECT_EQ(refusals.size(), 3U);
  ASSERT_EQ(log.edits.size(), 1U);
  EXPECT_EQ(log.edits[0].first, hf::EditType::Cut);
}

TEST_F(HairViewport, RegenerateToolEmitsAStrokeFromTheScalp) {
  EditLog log(*viewport_);
  viewport_->setSelection({1});
  viewport_->setTool(Tool::Regenerate);
  const auto points = line(scalpPixel(), QPoint(2, 10), 8);
  drag(points);
  ASSERT_EQ(log.regenerates.size(), 1U);
  EXPECT_TRUE(log.edits.empty());
  const hf::Stroke& stroke = log.regenerates[0];
  EXPECT_EQ(stroke.camera, viewport_->camera());
  ASSERT_EQ(stroke.points.size(), points.size());
  EXPECT_EQ(stroke.points.front(), Eigen::Vector2d(points.front().x(), points.front().y()));
  const auto curve = hf::unprojectStroke(stroke, head());
  ASSERT_TRUE(curve.has_value()) << curve.error().message;
}

namespace {

/// The master whose middle node is nearest the eye.
std::size_t masterNearestTheEye(const hf::StrandSet& masters, const hf::Camera& camera) {
  std::size_t m = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < masters.strandCount(); ++i) {
    const double d = (masters.begin(i)[masters.size(i) / 2] - camera.position).norm();
    if (d < best) {
      best = d;
      m = i;
    }
  }
  return m;
}

}  // namespace

TEST_F(HairViewport, DragMovesASelectedMasterNodeInTheCameraPlane) {
  EditLog log(*viewport_);
  const hf::StrandSet& masters = *result_->masters;
  const hf::Camera camera = viewport_->camera();
  const Eigen::Vector3d forward = (camera.focalPoint - camera.position).normalized();
  const std::size_t m = masterNearestTheEye(masters, camera);
  const std::int32_t wisp = masters.wisp[m];
  viewport_->setSelection({wisp});
  viewport_->setTool(Tool::Drag);

  const QPoint press = pixelOf(masters.begin(m)[masters.size(m) / 2]);
  // The grabbed node: the selected master's node nearest the press, root excluded.
  std::size_t node = 1;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < masters.size(m); ++k) {
    const double d = (hf::projectToPixel(camera, masters.begin(m)[k]) -
                      Eigen::Vector2d(press.x(), press.y()))
                         .norm();
    if (d < nearest) {
      nearest = d;
      node = k;
    }
  }
  const QPoint offset(36, -24);
  QTest::mousePress(viewport_.get(), Qt::LeftButton, Qt::NoModifier, press);
  EXPECT_TRUE(viewport_->sketching());
  for (int i = 1; i <= 6; ++i) QTest::mouseMove(viewport_.get(), press + offset * i / 6);
  QTest::mouseRelease(viewport_.get(), Qt::LeftButton, Qt::NoModifier, press + offset);
  EXPECT_FALSE(viewport_->sketching());
  expectSameCamera(viewport_->camera(), camera);  // dragging never turned the camera

  ASSERT_EQ(log.drags.size(), 1U);
  const auto& dragged = log.drags[0];
  EXPECT_EQ(dragged.wisp, wisp);
  EXPECT_EQ(dragged.node, static_cast<std::int32_t>(node));
  const Eigen::Vector3d p = masters.begin(m)[node];
  EXPECT_NEAR(dragged.translation.dot(forward), 0.0, 1e-9);
  const Eigen::Vector3d expected = onViewPlane(camera, press + offset, p) - p;
  EXPECT_NEAR((dragged.translation - expected).norm(), 0.0, 1e-9);
  // About 43 pixels at the node's depth.
  const double metresPerPixel = 2.0 * (p - camera.position).dot(forward) *
                                std::tan(0.5 * camera.viewAngle * std::numbers::pi / 180.0) / kHeight;
  const double pixels = std::hypot(offset.x(), offset.y());
  EXPECT_NEAR(dragged.translation.norm(), pixels * metresPerPixel, 0.2 * pixels * metresPerPixel);
  EXPECT_EQ(viewport_->selection(), std::vector<std::int32_t>{wisp});

  // Pressing far from every selected master's nodes grabs nothing.
  log.messages.clear();
  drag({QPoint(5, 5), QPoint(30, 30)});
  EXPECT_EQ(log.drags.size(), 1U);
  EXPECT_FALSE(log.messages.empty());
}

TEST_F(HairViewport, DragPreviewsEverySelectedMasterAsTheEditLeavesIt) {
  // Issue 9: the drag showed only the grabbed master, moved by another function than the edit
  // list's; now it shows every selected master as core's previewDrag leaves it.
  const hf::StrandSet& masters = *result_->masters;
  const hf::Camera camera = viewport_->camera();
  const std::size_t m = masterNearestTheEye(masters, camera);
  std::vector<std::int32_t> selection{masters.wisp[m]};
  for (std::size_t i = 0; i < masters.strandCount() && selection.size() < 4; ++i) {
    if (i != m) selection.push_back(masters.wisp[i]);
  }
  std::sort(selection.begin(), selection.end());
  viewport_->setSelection(selection);
  viewport_->setTool(Tool::Drag);
  const QPoint press = pixelOf(masters.begin(m)[masters.size(m) / 2]);
  QTest::mousePress(viewport_.get(), Qt::LeftButton, Qt::NoModifier, press);
  const QPoint to = press + QPoint(30, -20);
  QTest::mouseMove(viewport_.get(), to);
  const hf::StrandSet shown = viewport_->dragPreview();
  QTest::mouseRelease(viewport_.get(), Qt::LeftButton, Qt::NoModifier, to);
  EXPECT_EQ(viewport_->dragPreview().strandCount(), 0U);  // gone with the release
  ASSERT_EQ(shown.strandCount(), selection.size());
  // The grabbed node: the selected masters' node nearest the press (root excluded).
  std::size_t grabbed = m, node = 1;
  double nearest = std::numeric_limits<double>::infinity();
  for (const std::int32_t w : selection) {
    const auto i = static_cast<std::size_t>(w);
    for (std::size_t k = 1; k < masters.size(i); ++k) {
      const double d = (hf::projectToPixel(camera, masters.begin(i)[k]) - Eigen::Vector2d(press.x(), press.y())).norm();
      if (d <= nearest) {
        nearest = d;
        grabbed = i;
        node = k;
      }
    }
  }
  const Eigen::Vector3d p = masters.begin(grabbed)[node];
  const hf::WispEdit edit = hf::makeDragEdit(masters, selection, masters.wisp[grabbed], node, onViewPlane(camera, to, p) - p);
  const hf::StrandSet expected = hf::previewDrag(masters, edit, result_->editContext());
  ASSERT_EQ(expected.strandCount(), shown.strandCount());
  EXPECT_EQ(shown.wisp, expected.wisp);
  for (std::size_t s = 0; s < shown.strandCount(); ++s) {
    ASSERT_EQ(shown.size(s), expected.size(s));
    for (std::size_t k = 0; k < shown.size(s); ++k) {
      EXPECT_NEAR((shown.begin(s)[k] - expected.begin(s)[k]).norm(), 0.0, 1e-9) << s << "/" << k;
    }
  }
}

TEST_F(HairViewport, DragWithoutASelectionSelectsTheGrabbedWisp) {
  EditLog log(*viewport_);
  const hf::StrandSet& masters = *result_->masters;
  const hf::Camera camera = viewport_->camera();
  std::size_t m = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < masters.strandCount(); ++i) {
    const double d = (masters.begin(i)[masters.size(i) - 1] - camera.position).norm();
    if (d < best) {
      best = d;
      m = i;
    }
  }
  viewport_->setTool(Tool::Drag);
  const QPoint press = pixelOf(masters.begin(m)[masters.size(m) - 1]);
  drag({press, press + QPoint(0, 10), press + QPoint(0, 20)});
  ASSERT_EQ(log.drags.size(), 1U);
  ASSERT_EQ(viewport_->selection().size(), 1U);
  EXPECT_EQ(viewport_->selection()[0], log.drags[0].wisp);
}

TEST_F(HairViewport, SelectionSurvivesResultsWhileItsWispsExist) {
  EditLog log(*viewport_);
  viewport_->setSelection({2, 15, 999, -1});
  EXPECT_EQ(viewport_->selection(), (std::vector<std::int32_t>{2, 15}));  // 20 wisps
  viewport_->showResult(result_, pipelineFixture().document);
  EXPECT_EQ(viewport_->selection(), (std::vector<std::int32_t>{2, 15}));
  ASSERT_EQ(log.selections.size(), 1U);
  viewport_->showResult(std::make_shared<const hf::PipelineResult>(hf::test::tinyResult(12, 2)),
                        pipelineFixture().document);
  EXPECT_EQ(viewport_->selection(), std::vector<std::int32_t>{2});
  ASSERT_EQ(log.selections.size(), 2U);
  EXPECT_EQ(log.selections[1], std::vector<std::int32_t>{2});
  EXPECT_EQ(viewport_->scene().selectedWisps(), std::vector<std::int32_t>{2});
  viewport_->setSelection({});
  EXPECT_EQ(log.selections.size(), 3U);
  viewport_->setSelection({});
  EXPECT_EQ(log.selections.size(), 3U);  // unchanged: no signal
}

TEST(HairScene, StrandColoringPicksTheArrayAndPalette) {
  hf::widgets::HairScene scene;
  scene.setResult(hf::test::tinyResult());
  vtkMapper* masters = scene.mastersActor()->GetMapper();
  vtkMapper* members = scene.membersActor()->GetMapper();
  EXPECT_EQ(scene.strandColoring(), StrandColoring::Wisp);
  EXPECT_FALSE(masters->GetScalarVisibility());
  EXPECT_TRUE(members->GetScalarVisibility());
  EXPECT_EQ(members->GetColorMode(), VTK_COLOR_MODE_DIRECT_SCALARS);
  EXPECT_STREQ(members->GetArrayName(), "colours");
  EXPECT_EQ(visibleProps2D(scene.overlayRenderer()), 0);

  scene.setStrandColoring(StrandColoring::StopReason);
  // The legend names the reasons that occur, with their strand counts.
  EXPECT_EQ(visibleProps2D(scene.overlayRenderer()), 1);
  vtkLegendBoxActor* legend = stopLegend(scene.overlayRenderer());
  ASSERT_NE(legend, nullptr);
  EXPECT_TRUE(legend->GetVisibility());
  ASSERT_EQ(legend->GetNumberOfEntries(), 2);
  EXPECT_STREQ(legend->GetEntryString(0), "max nodes  12");
  EXPECT_STREQ(legend->GetEntryString(1), "member length  96");
  for (vtkMapper* mapper : {masters, members}) {
    EXPECT_TRUE(mapper->GetScalarVisibility());
    EXPECT_EQ(mapper->GetColorMode(), VTK_COLOR_MODE_MAP_SCALARS);
    EXPECT_STREQ(mapper->GetArrayName(), "stop");
  }
  // Every stop code maps to its fixed legend colour.
  auto* table = vtkLookupTable::SafeDownCast(members->GetLookupTable());
  ASSERT_NE(table, nullptr);
  for (int k = 0; k < hf::kStopReasonCount; ++k) {
    double rgb[3];
    table->GetColor(k, rgb);
    const auto expected = hf::widgets::stopReasonColor(static_cast<hf::StopReason>(k));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(rgb[c], expected[c], kColourTolerance);  // bytes
  }

  scene.setStrandColoring(StrandColoring::Parameter);
  EXPECT_EQ(members->GetScalarMode(), VTK_SCALAR_MODE_USE_POINT_FIELD_DATA);
  EXPECT_STREQ(members->GetArrayName(), "s");
  EXPECT_EQ(members->GetColorMode(), VTK_COLOR_MODE_MAP_SCALARS);
  EXPECT_EQ(visibleProps2D(scene.overlayRenderer()), 1);  // the s colour bar

  scene.setStrandColoring(StrandColoring::WispFalseColor);
  EXPECT_EQ(visibleProps2D(scene.overlayRenderer()), 0);
  EXPECT_EQ(members->GetScalarMode(), VTK_SCALAR_MODE_USE_CELL_FIELD_DATA);
  EXPECT_STREQ(masters->GetArrayName(), "wispColours");
  // Kept across results, on the new actors.
  scene.setResult(hf::test::tinyResult());
  EXPECT_STREQ(scene.membersActor()->GetMapper()->GetArrayName(), "wispColours");
}

TEST(HairScene, StrandLegendsCanBeTurnedOff) {
  hf::widgets::HairSceneStyle style;
  style.strandLegend = false;
  hf::widgets::HairScene scene(style);
  scene.setResult(hf::test::tinyResult());
  for (const auto coloring : {StrandColoring::StopReason, StrandColoring::Parameter}) {
    scene.setStrandColoring(coloring);
    EXPECT_EQ(visibleProps2D(scene.overlayRenderer()), 0);
  }
  hf::widgets::HairScene empty;
  empty.setStrandColoring(StrandColoring::StopReason);
  EXPECT_EQ(visibleProps2D(empty.overlayRenderer()), 0);  // no strands, no legend
}

TEST(HairScene, PalettesAreFixedAndDistinct) {
  for (int a = 0; a < hf::kStopReasonCount; ++a) {
    for (int b = a + 1; b < hf::kStopReasonCount; ++b) {
      const auto ca = hf::widgets::stopReasonColor(static_cast<hf::StopReason>(a));
      const auto cb = hf::widgets::stopReasonColor(static_cast<hf::StopReason>(b));
      EXPECT_GT(std::abs(ca[0] - cb[0]) + std::abs(ca[1] - cb[1]) + std::abs(ca[2] - cb[2]), 0.2);
    }
  }
  for (std::size_t i = 0; i < 100; ++i) {
    const auto c0 = hf::widgets::categoricalColor(i);
    const auto c1 = hf::widgets::categoricalColor(i + 1);
    EXPECT_GT(std::abs(c0[0] - c1[0]) + std::abs(c0[1] - c1[1]) + std::abs(c0[2] - c1[2]), 0.15);
    for (const double channel : c0) {
      EXPECT_GE(channel, 0.0);
      EXPECT_LE(channel, 1.0);
    }
  }
  const auto root = hf::widgets::parameterColor(0.0);
  const auto tip = hf::widgets::parameterColor(1.0);
  EXPECT_NEAR(root[0], 0.267, 1e-9);  // viridis ends: dark purple to yellow
  EXPECT_NEAR(tip[1], 0.906, 1e-9);
}

TEST(HairScene, MasterTubeCellsNameTheirStrand) {
  const hf::PipelineResult result = hf::test::tinyResult(12, 8);
  hf::widgets::HairScene scene;
  scene.setResult(result);
  auto* tube = vtkTubeFilter::SafeDownCast(scene.mastersActor()->GetMapper()->GetInputAlgorithm());
  ASSERT_NE(tube, nullptr);
  tube->Update();
  auto* ids = vtkIntArray::SafeDownCast(tube->GetOutput()->GetCellData()->GetArray("strand"));
  ASSERT_NE(ids, nullptr);
  EXPECT_GT(ids->GetNumberOfTuples(), static_cast<vtkIdType>(result.masters->strandCount()));
  std::vector<int> seen(result.masters->strandCount(), 0);
  for (vtkIdType c = 0; c < ids->GetNumberOfTuples(); ++c) {
    const int strand = ids->GetValue(c);
    ASSERT_GE(strand, 0);
    ASSERT_LT(static_cast<std::size_t>(strand), seen.size());
    ++seen[static_cast<std::size_t>(strand)];
  }
  for (const int count : seen) EXPECT_GT(count, 0);
  auto* members = vtkDataSet::SafeDownCast(scene.membersActor()->GetMapper()->GetInput());
  ASSERT_NE(members, nullptr);
  auto* memberIds = vtkIntArray::SafeDownCast(members->GetCellData()->GetArray("strand"));
  ASSERT_NE(memberIds, nullptr);
  for (vtkIdType c = 0; c < memberIds->GetNumberOfTuples(); ++c) {
    EXPECT_EQ(memberIds->GetValue(c), static_cast<int>(c));
  }
}

TEST(HairScene, RegionsLayerColoursTheScalpByNearestMasterRoot) {
  hf::PipelineResult result = hf::test::tinyResult(12, 8);
  auto regions = std::make_shared<hf::WispRegions>();
  for (std::size_t m = 0; m < result.masters->strandCount(); ++m) {
    regions->centres.push_back(result.masters->begin(m)[0]);
  }
  result.regions = regions;
  hf::widgets::HairScene scene;
  scene.setResult(result);
  ASSERT_EQ(scene.actorCount(Layer::Regions), 1);
  EXPECT_FALSE(scene.layerVisible(Layer::Regions));  // starts hidden

  vtkActor* actor = nullptr;
  auto* actors = scene.renderer()->GetActors();
  actors->InitTraversal();
  while (vtkActor* a = actors->GetNextActor()) {
    auto* data = vtkDataSet::SafeDownCast(a->GetMapper()->GetInput());
    if (data != nullptr && data->GetCellData()->GetArray("regions") != nullptr) actor = a;
  }
  ASSERT_NE(actor, nullptr);
  EXPECT_FALSE(actor->GetVisibility());
  scene.setLayerVisible(Layer::Regions, true);
  EXPECT_TRUE(actor->GetVisibility());
  EXPECT_STREQ(actor->GetMapper()->GetArrayName(), "regions");

  auto* data = vtkDataSet::SafeDownCast(actor->GetMapper()->GetInput());
  auto* colours = vtkUnsignedCharArray::SafeDownCast(data->GetCellData()->GetArray("regions"));
  ASSERT_NE(colours, nullptr);
  ASSERT_GT(data->GetNumberOfCells(), 0);
  const auto& centres = regions->centres;
  for (vtkIdType c = 0; c < data->GetNumberOfCells(); c += 7) {
    vtkPoints* corners = data->GetCell(c)->GetPoints();
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (vtkIdType k = 0; k < corners->GetNumberOfPoints(); ++k) {
      centroid += toVector(corners->GetPoint(k));
    }
    centroid /= static_cast<double>(corners->GetNumberOfPoints());
    std::vector<double> distance;
    for (const auto& centre : centres) distance.push_back((centre - centroid).norm());
    const auto order = std::min_element(distance.begin(), distance.end()) - distance.begin();
    auto sorted = distance;
    std::sort(sorted.begin(), sorted.end());
    if (sorted[1] - sorted[0] < 1e-4) continue;  // too near a boundary to judge in floats
    const auto expected = hf::widgets::categoricalColor(static_cast<std::size_t>(order));
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(colours->GetComponent(c, k) / 255.0, expected[static_cast<std::size_t>(k)],
                  kColourTolerance);
    }
  }

  // Results without regions have no region actor.
  scene.setResult(hf::test::tinyResult());
  EXPECT_EQ(scene.actorCount(Layer::Regions), 0);
}

TEST(HairScene, HighlightedCurveIsThickerAndHiddenCurvesStayHidden) {
  hf::widgets::HairScene scene;
  scene.setResult(hf::test::tinyResult());
  const auto tubeRadius = [](vtkActor* actor) {
    auto* tube = vtkTubeFilter::SafeDownCast(actor->GetMapper()->GetInputAlgorithm());
    return tube != nullptr ? tube->GetRadius() : -1.0;
  };
  ASSERT_EQ(scene.curveActors(0).size(), 1U);  // straight: its tube
  ASSERT_EQ(scene.curveActors(1).size(), 3U);  // ponytail: tail, circle, tie point
  ASSERT_EQ(scene.curveActors(2).size(), 2U);  // curl: centre and wavy line
  EXPECT_TRUE(scene.curveActors(3).empty());
  const double straight = tubeRadius(scene.curveActors(0)[0]);
  const double tail = tubeRadius(scene.curveActors(1)[0]);
  double before[3];
  scene.curveActors(1)[0]->GetProperty()->GetColor(before);

  scene.highlightCurve(1);
  EXPECT_EQ(scene.highlightedCurve(), 1);
  EXPECT_GT(tubeRadius(scene.curveActors(1)[0]), 1.5 * tail);
  EXPECT_NEAR(tubeRadius(scene.curveActors(0)[0]), straight, 1e-12);
  double lit[3];
  scene.curveActors(1)[0]->GetProperty()->GetColor(lit);
  EXPECT_GT(lit[0] + lit[1] + lit[2], before[0] + before[1] + before[2] + 0.2);
  scene.highlightCurve(-1);
  EXPECT_NEAR(tubeRadius(scene.curveActors(1)[0]), tail, 1e-12);

  scene.setCurveHidden(2, true);
  EXPECT_TRUE(scene.curveHidden(2));
  for (vtkActor* actor : scene.curveActors(2)) EXPECT_FALSE(actor->GetVisibility());
  for (vtkActor* actor : scene.curveActors(1)) EXPECT_TRUE(actor->GetVisibility());
  // The layer switch and a new result keep the curve hidden.
  scene.setLayerVisible(Layer::Curves, false);
  scene.setLayerVisible(Layer::Curves, true);
  scene.setResult(hf::test::tinyResult());
  for (vtkActor* actor : scene.curveActors(2)) EXPECT_FALSE(actor->GetVisibility());
  for (vtkActor* actor : scene.curveActors(0)) EXPECT_TRUE(actor->GetVisibility());
  int visibleGhosts = 0;
  auto* ghosts = scene.overlayRenderer()->GetActors();
  ghosts->InitTraversal();
  while (vtkActor* ghost = ghosts->GetNextActor()) visibleGhosts += ghost->GetVisibility();
  EXPECT_EQ(visibleGhosts, 4 + 1);  // curves 0 and 1, and the head occluder
  scene.setCurveHidden(2, false);
  for (vtkActor* actor : scene.curveActors(2)) EXPECT_TRUE(actor->GetVisibility());
}

TEST(HairScene, ResetCameraKeepsTheDirectionAndFramesTheHair) {
  hf::widgets::HairScene scene;
  scene.setResult(hf::test::tinyResult());
  ASSERT_TRUE(scene.setView("side").has_value());
  vtkCamera* camera = scene.renderer()->GetActiveCamera();
  const Eigen::Vector3d framedPosition = toVector(camera->GetPosition());
  camera->Dolly(3.0);  // far too close
  camera->SetFocalPoint(1.0, 1.0, 1.0);
  camera->SetPosition(2.0, 1.0, 1.0);  // still looking along -x
  scene.resetCamera();
  EXPECT_NEAR((toVector(camera->GetPosition()) - framedPosition).norm(), 0.0, 1e-9);
}

TEST(HairScene, FrameWispLooksAtItsMasterFromTheSameDirection) {
  hf::widgets::HairScene scene;
  const hf::PipelineResult result = hf::test::tinyResult();
  scene.setResult(result);
  ASSERT_TRUE(scene.setView("front").has_value());
  vtkCamera* camera = scene.renderer()->GetActiveCamera();
  const Eigen::Vector3d direction =
      (toVector(camera->GetFocalPoint()) - toVector(camera->GetPosition())).normalized();
  const double wholeDistance = camera->GetDistance();
  const hf::StrandSet& masters = *result.masters;
  const std::size_t last = masters.strandCount() - 1;
  ASSERT_TRUE(scene.frameWisp(masters.wisp[last]).has_value());
  const Eigen::Vector3d after =
      (toVector(camera->GetFocalPoint()) - toVector(camera->GetPosition())).normalized();
  EXPECT_NEAR((after - direction).norm(), 0.0, 1e-9);
  // The focal point lies on the line of sight through the master's middle region.
  Eigen::Vector3d lo = masters.begin(last)[0], hi = lo;
  for (std::size_t k = 0; k < masters.size(last); ++k) {
    lo = lo.cwiseMin(masters.begin(last)[k]);
    hi = hi.cwiseMax(masters.begin(last)[k]);
  }
  const Eigen::Vector3d offset = toVector(camera->GetFocalPoint()) - 0.5 * (lo + hi);
  EXPECT_LT((offset - offset.dot(after) * after).norm(), 0.5 * (hi - lo).norm() + 1e-9);
  EXPECT_LE(camera->GetDistance(), wholeDistance + 1e-9);

  const auto missing = scene.frameWisp(100000);
  ASSERT_FALSE(missing.has_value());
  EXPECT_EQ(missing.error().message, "frame: there is no wisp 100000 in the shown result");
}

// Two curves of the same type: the arrows they set still differ, each in its curve's colour.
TEST_F(HairViewport, ConstraintArrowsTakeTheColourOfTheCurveThatSetThem) {
  const auto head = hf::test::mannequinHeadModel();
  const hf::HairstyleDocument document = hf::test::documentWith(
      {hf::test::fallingCurve(*head, -60), hf::test::fallingCurve(*head, 60)}, 20, 5);
  hf::Pipeline pipeline;
  auto run = pipeline.run(document, hf::test::dataPath("styles"));
  ASSERT_TRUE(run.has_value()) << run.error().message;
  const auto result = std::make_shared<const hf::PipelineResult>(std::move(*run));
  viewport_->showResult(result, document);
  const auto colors = viewport_->fieldLayers().constraintArrowColors();
  const hf::VectorField& field = *result->field;
  std::vector<std::int32_t> curveOfArrow;
  for (std::size_t i = 0; i < field.constrained.size(); ++i) {
    if (field.constrained[i] != 0) curveOfArrow.push_back(field.curve[i]);
  }
  ASSERT_EQ(colors.size(), curveOfArrow.size());
  std::array<int, 2> seen{};
  for (std::size_t a = 0; a < colors.size(); ++a) {
    const std::int32_t curve = curveOfArrow[a];
    ASSERT_TRUE(curve == 0 || curve == 1);
    ++seen[static_cast<std::size_t>(curve)];
    const auto expected = hf::widgets::curveIdentityColor(static_cast<std::size_t>(curve));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(colors[a][c], expected[static_cast<std::size_t>(c)], 1.0 / 255.0);
  }
  EXPECT_GT(seen[0], 0);
  EXPECT_GT(seen[1], 0);
  const auto c0 = hf::widgets::curveIdentityColor(0), c1 = hf::widgets::curveIdentityColor(1);
  EXPECT_GT(std::abs(c0[0] - c1[0]) + std::abs(c0[1] - c1[1]) + std::abs(c0[2] - c1[2]), 0.3);
}

// Level of detail: the preview while the trackball turns the camera, the full frame once it
// has been still for a moment; a new result shows its preview first, then the full frame.
TEST_F(HairViewport, PreviewWhileTheCameraMovesFullFrameWhenStill) {
  viewport_->setTool(Tool::Navigate);
  const QPoint centre(kWidth / 2, kHeight / 2);
  QTest::mousePress(viewport_.get(), Qt::LeftButton, Qt::NoModifier, centre);
  QTest::mouseMove(viewport_.get(), centre + QPoint(20, 0));
  QTest::mouseMove(viewport_.get(), centre + QPoint(40, 0));
  EXPECT_TRUE(viewport_->scene().preview());
  QTest::mouseRelease(viewport_.get(), Qt::LeftButton, Qt::NoModifier, centre + QPoint(40, 0));
  // The full frame is scheduled, or (on a loaded machine, where rendering the release takes
  // longer than the still delay and lets the timer fire) already shown.
  EXPECT_TRUE(viewport_->stillPending() || !viewport_->scene().preview());
  QElapsedTimer clock;
  clock.start();
  while (viewport_->stillPending() && clock.elapsed() < 2000) QTest::qWait(10);
  EXPECT_FALSE(viewport_->stillPending());
  EXPECT_FALSE(viewport_->scene().preview());

  viewport_->showResult(result_, pipelineFixture().document);
  EXPECT_TRUE(viewport_->scene().preview());
  clock.restart();
  while (viewport_->scene().preview() && clock.elapsed() < 2000) QTest::qWait(10);
  EXPECT_FALSE(viewport_->scene().preview());
}
