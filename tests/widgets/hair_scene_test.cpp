// SPDX-License-Identifier: GPL-3.0-or-later
// The scene is built and framed without a window, so these tests need no OpenGL context.
#include "hf/widgets/hair_scene.h"

#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCamera.h>
#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkMapper.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <vector>
#include <numbers>

#include "widgets/tiny_result.h"

namespace {

constexpr double kDirectionTolerance = 1e-9;

int visibleActors(vtkRenderer* renderer) {
  int count = 0;
  vtkActorCollection* actors = renderer->GetActors();
  actors->InitTraversal();
  while (vtkActor* actor = actors->GetNextActor()) count += actor->GetVisibility();
  return count;
}

Eigen::Vector3d toVector(const double* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

}  // namespace

TEST(HairScene, BuildsActorsForEveryLayer) {
  hf::widgets::HairScene scene;
  EXPECT_TRUE(scene.bounds().empty());
  scene.setResult(hf::test::tinyResult());
  EXPECT_EQ(scene.actorCount(hf::widgets::Layer::Head), 1);
  EXPECT_EQ(scene.actorCount(hf::widgets::Layer::Scalp), 1);
  EXPECT_EQ(scene.actorCount(hf::widgets::Layer::Masters), 1);
  EXPECT_EQ(scene.actorCount(hf::widgets::Layer::Members), 1);
  // straight: 1 tube; ponytail: tail, circle, tie sphere; curl: centre and wavy tubes.
  EXPECT_EQ(scene.actorCount(hf::widgets::Layer::Curves), 6);
  // ... and the members' preview subset.
  EXPECT_EQ(scene.renderer()->GetActors()->GetNumberOfItems(), 11);
  EXPECT_FALSE(scene.bounds().empty());
}

TEST(HairScene, APreviewDrawsOneMemberInFourWithoutAntiAliasing) {
  hf::widgets::HairScene scene;
  const hf::PipelineResult result = hf::test::tinyResult();
  scene.setResult(result);
  vtkActor* all = scene.membersActor();
  vtkActor* preview = scene.membersPreviewActor();
  ASSERT_NE(all, nullptr);
  ASSERT_NE(preview, nullptr);
  EXPECT_FALSE(scene.preview());
  EXPECT_TRUE(all->GetVisibility());
  EXPECT_FALSE(preview->GetVisibility());
  EXPECT_TRUE(scene.renderer()->GetUseFXAA());
  EXPECT_NEAR(preview->GetProperty()->GetLineWidth(), 1.8 * all->GetProperty()->GetLineWidth(), 1e-5);

  scene.setPreview(true);
  EXPECT_FALSE(all->GetVisibility());
  EXPECT_TRUE(preview->GetVisibility());
  EXPECT_FALSE(scene.renderer()->GetUseFXAA());
  const auto members = static_cast<vtkIdType>(result.members->strandCount());
  auto* subset = vtkPolyData::SafeDownCast(preview->GetMapper()->GetInput());
  ASSERT_NE(subset, nullptr);
  EXPECT_EQ(subset->GetNumberOfCells(), (members + 3) / 4);
  // The kept lines still name their own member.
  auto* strand = vtkIntArray::SafeDownCast(subset->GetCellData()->GetArray("strand"));
  ASSERT_NE(strand, nullptr);
  auto* fullStrand = vtkIntArray::SafeDownCast(
      vtkPolyData::SafeDownCast(all->GetMapper()->GetInput())->GetCellData()->GetArray("strand"));
  ASSERT_NE(fullStrand, nullptr);
  for (vtkIdType c = 0; c < subset->GetNumberOfCells(); ++c) {
    EXPECT_EQ(strand->GetValue(c), fullStrand->GetValue(4 * c));
  }

  // Its lines are the members' own: same points, and the selection tint follows.
  auto* full = vtkPolyData::SafeDownCast(all->GetMapper()->GetInput());
  ASSERT_NE(full, nullptr);
  ASSERT_GT(subset->GetNumberOfCells(), 1);
  EXPECT_EQ(subset->GetCell(1)->GetNumberOfPoints(), full->GetCell(4)->GetNumberOfPoints());
  double a[3], b[3];
  subset->GetPoint(subset->GetCell(1)->GetPointId(0), a);
  full->GetPoint(full->GetCell(4)->GetPointId(0), b);
  EXPECT_EQ(Eigen::Vector3d(a[0], a[1], a[2]), Eigen::Vector3d(b[0], b[1], b[2]));
  scene.setSelectedWisps({result.members->wisp[4]});
  auto* tint = vtkUnsignedCharArray::SafeDownCast(subset->GetPointData()->GetArray("selectionColours"));
  auto* fullTint = vtkUnsignedCharArray::SafeDownCast(full->GetPointData()->GetArray("selectionColours"));
  ASSERT_NE(tint, nullptr);
  ASSERT_NE(fullTint, nullptr);
  const vtkIdType p = subset->GetCell(1)->GetPointId(0);
  const vtkIdType q = full->GetCell(4)->GetPointId(0);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(tint->GetComponent(p, c), fullTint->GetComponent(q, c));

  // A new result keeps the preview; hiding the layer hides both.
  scene.setResult(result);
  EXPECT_TRUE(scene.preview());
  EXPECT_TRUE(scene.membersPreviewActor()->GetVisibility());
  scene.setLayerVisible(hf::widgets::Layer::Members, false);
  EXPECT_FALSE(scene.membersActor()->GetVisibility());
  EXPECT_FALSE(scene.membersPreviewActor()->GetVisibility());
  scene.setPreview(false);
  EXPECT_FALSE(scene.membersActor()->GetVisibility());
  scene.setLayerVisible(hf::widgets::Layer::Members, true);
  EXPECT_TRUE(scene.membersActor()->GetVisibility());
  EXPECT_FALSE(scene.membersPreviewActor()->GetVisibility());
}

TEST(HairScene, SetResultReplacesActors) {
  hf::widgets::HairScene scene;
  scene.setResult(hf::test::tinyResult());
  hf::PipelineResult headOnly;
  headOnly.head = hf::test::sphereHead(2);
  scene.setResult(headOnly);
  EXPECT_EQ(scene.renderer()->GetActors()->GetNumberOfItems(), 2);
  EXPECT_EQ(scene.actorCount(hf::widgets::Layer::Members), 0);
  EXPECT_EQ(scene.actorCount(hf::widgets::Layer::Curves), 0);
}

TEST(HairScene, LayerTogglesHideTheirActorsAndPersistAcrossResults) {
  hf::widgets::HairScene scene;
  scene.setResult(hf::test::tinyResult());
  EXPECT_EQ(visibleActors(scene.renderer()), 10);
  scene.setLayerVisible(hf::widgets::Layer::Curves, false);
  EXPECT_FALSE(scene.layerVisible(hf::widgets::Layer::Curves));
  EXPECT_EQ(visibleActors(scene.renderer()), 4);
  scene.setLayerVisible(hf::widgets::Layer::Members, false);
  EXPECT_EQ(visibleActors(scene.renderer()), 3);
  scene.setResult(hf::test::tinyResult());
  EXPECT_EQ(visibleActors(scene.renderer()), 3);
  scene.setLayerVisible(hf::widgets::Layer::Curves, true);
  EXPECT_EQ(visibleActors(scene.renderer()), 9);
}

TEST(HairScene, OverlayHoldsCurveGhostsAndAHeadOccluder) {
  hf::widgets::HairScene scene;
  scene.setResult(hf::test::tinyResult());
  vtkRenderer* overlay = scene.overlayRenderer();
  EXPECT_EQ(overlay->GetLayer(), 1);
  EXPECT_EQ(overlay->GetActiveCamera(), scene.renderer()->GetActiveCamera());
  EXPECT_EQ(overlay->GetActors()->GetNumberOfItems(), 7);  // 6 curve ghosts + the occluder
  scene.setLayerVisible(hf::widgets::Layer::Curves, false);
  EXPECT_EQ(visibleActors(overlay), 1);
  scene.setLayerVisible(hf::widgets::Layer::Head, false);
  EXPECT_EQ(visibleActors(overlay), 0);
  scene.setLayerVisible(hf::widgets::Layer::Curves, true);
  EXPECT_EQ(visibleActors(overlay), 6);
}

TEST(HairScene, UnknownViewIsRejected) {
  hf::widgets::HairScene scene;
  const auto framed = scene.setView("diagonal");
  ASSERT_FALSE(framed.has_value());
  EXPECT_EQ(framed.error().code, hf::ErrorCode::BadParameter);
}

TEST(HairScene, ViewsLookAlongTheirAxes) {
  hf::widgets::HairScene scene;
  scene.setResult(hf::test::tinyResult());
  struct Case {
    const char* view;
    Eigen::Vector3d direction;
    Eigen::Vector3d up;
  };
  const Case cases[] = {{"front", -Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY()},
                        {"side", -Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()},
                        {"back", Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY()},
                        {"top", -Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ()}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.view);
    ASSERT_TRUE(scene.setView(c.view).has_value());
    vtkCamera* camera = scene.renderer()->GetActiveCamera();
    const Eigen::Vector3d direction =
        (toVector(camera->GetFocalPoint()) - toVector(camera->GetPosition())).normalized();
    EXPECT_NEAR(direction.dot(c.direction), 1.0, kDirectionTolerance);
    EXPECT_NEAR(toVector(camera->GetViewUp()).dot(c.up), 1.0, kDirectionTolerance);
  }
}

TEST(HairScene, FrontViewFramesEveryStrandPoint) {
  const hf::PipelineResult result = hf::test::tinyResult();
  hf::widgets::HairScene scene;
  scene.setResult(result);
  ASSERT_TRUE(scene.setView("front").has_value());
  vtkCamera* camera = scene.renderer()->GetActiveCamera();
  const Eigen::Vector3d position = toVector(camera->GetPosition());
  const Eigen::Vector3d direction = (toVector(camera->GetFocalPoint()) - position).normalized();
  const Eigen::Vector3d up = toVector(camera->GetViewUp());
  const Eigen::Vector3d right = direction.cross(up);
  // Without a window the scene frames for a 4:3 viewport.
  const double tanHalf = std::tan(0.5 * camera->GetViewAngle() * std::numbers::pi / 180.0);
  double widest = 0.0;
  for (const auto& p : result.members->points) {
    const Eigen::Vector3d rel = p - position;
    const double depth = rel.dot(direction);
    ASSERT_GT(depth, 0.0);
    const double x = std::abs(rel.dot(right)) / (depth * tanHalf * 4.0 / 3.0);
    const double y = std::abs(rel.dot(up)) / (depth * tanHalf);
    EXPECT_LE(x, 1.0);
    EXPECT_LE(y, 1.0);
    widest = std::max({widest, x, y});
  }
  EXPECT_GT(widest, 0.6);  // framed, not lost in the distance
}

TEST(HairScene, SelectedWispsAreHighlightedAndKeptAcrossResults) {
  hf::widgets::HairScene scene;
  const hf::widgets::HairSceneStyle style;
  scene.setResult(hf::test::tinyResult());
  EXPECT_EQ(scene.selectedMastersActor(), nullptr);
  const int actors = scene.renderer()->GetActors()->GetNumberOfItems();
  const int ghosts = scene.overlayRenderer()->GetActors()->GetNumberOfItems();

  scene.setSelectedWisps({3, 1, 3});
  EXPECT_EQ(scene.selectedWisps(), (std::vector<std::int32_t>{1, 3}));
  vtkActor* selected = scene.selectedMastersActor();
  ASSERT_NE(selected, nullptr);
  // One thick tube in the scene and its see-through copy in the overlay.
  EXPECT_EQ(scene.renderer()->GetActors()->GetNumberOfItems(), actors + 1);
  EXPECT_EQ(scene.overlayRenderer()->GetActors()->GetNumberOfItems(), ghosts + 1);
  double colour[3];
  selected->GetProperty()->GetColor(colour);
  EXPECT_NEAR(colour[1], style.selection[1], 1e-9);
  auto* tube = vtkTubeFilter::SafeDownCast(selected->GetMapper()->GetInputAlgorithm());
  ASSERT_NE(tube, nullptr);
  EXPECT_GT(tube->GetRadius(), style.masterTubeRadius);
  auto* input = vtkPolyData::SafeDownCast(tube->GetInput());
  ASSERT_NE(input, nullptr);
  EXPECT_EQ(input->GetNumberOfCells(), 2);
  auto* strandIds = vtkIntArray::SafeDownCast(input->GetCellData()->GetArray("strand"));
  ASSERT_NE(strandIds, nullptr);
  EXPECT_EQ(strandIds->GetValue(0), 1);  // the masters' own indices
  EXPECT_EQ(strandIds->GetValue(1), 3);

  // Members: selected ones tinted towards the selection colour, the others dimmed.
  vtkMapper* members = scene.membersActor()->GetMapper();
  EXPECT_STREQ(members->GetArrayName(), "selectionColours");
  auto* data = vtkPolyData::SafeDownCast(members->GetInput());
  ASSERT_NE(data, nullptr);
  auto* base = vtkUnsignedCharArray::SafeDownCast(data->GetPointData()->GetArray("colours"));
  auto* tinted =
      vtkUnsignedCharArray::SafeDownCast(data->GetPointData()->GetArray("selectionColours"));
  auto* wisps = vtkIntArray::SafeDownCast(data->GetCellData()->GetArray("wisp"));
  ASSERT_NE(base, nullptr);
  ASSERT_NE(tinted, nullptr);
  ASSERT_NE(wisps, nullptr);
  int brighter = 0, dimmer = 0;
  for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c) {
    const vtkIdType p = data->GetCell(c)->GetPointId(0);
    const bool chosen = wisps->GetValue(c) == 1 || wisps->GetValue(c) == 3;
    if (chosen && tinted->GetValue(3 * p + 1) > base->GetValue(3 * p + 1)) ++brighter;
    if (!chosen && tinted->GetValue(3 * p) < base->GetValue(3 * p)) ++dimmer;
  }
  EXPECT_EQ(brighter, 2 * 8);
  EXPECT_EQ(dimmer, static_cast<int>(data->GetNumberOfCells()) - 2 * 8);

  // The highlight follows the Masters layer, survives a new result and goes when cleared.
  scene.setLayerVisible(hf::widgets::Layer::Masters, false);
  EXPECT_FALSE(scene.selectedMastersActor()->GetVisibility());
  scene.setLayerVisible(hf::widgets::Layer::Masters, true);
  scene.setResult(hf::test::tinyResult(4, 2));
  ASSERT_NE(scene.selectedMastersActor(), nullptr);
  EXPECT_TRUE(scene.selectedMastersActor()->GetVisibility());
  scene.setSelectedWisps({});
  EXPECT_EQ(scene.selectedMastersActor(), nullptr);
  EXPECT_STREQ(scene.membersActor()->GetMapper()->GetArrayName(), "colours");
}

namespace hf::widgets {
namespace {

TEST(HairScene, HeadOpacityAppliesToTheHeadAndSurvivesNewResults) {
  const PipelineResult result = hf::test::tinyResult();
  HairScene scene;
  scene.setResult(result);
  scene.setHeadOpacity(0.35);
  EXPECT_NEAR(scene.headOpacity(), 0.35, 1e-12);
  scene.setResult(result);
  int checked = 0;
  vtkActorCollection* actors = scene.renderer()->GetActors();
  actors->InitTraversal();
  for (vtkActor* a = actors->GetNextActor(); a != nullptr; a = actors->GetNextActor()) {
    if (a->GetProperty()->GetOpacity() < 0.99) ++checked;
  }
  EXPECT_GE(checked, 2);  // head and scalp
  scene.setHeadOpacity(7.0);
  EXPECT_NEAR(scene.headOpacity(), 1.0, 1e-12);
}

}  // namespace
}  // namespace hf::widgets
