// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/widgets/hair_scene.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkLightKit.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkShaderProperty.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "hf/widgets/vtk_convert.h"

namespace hf::widgets {

namespace {

constexpr double kFrameMargin = 1.06;            // framed extent / tight extent
constexpr std::size_t kMaxFramePoints = 60000;   // points kept to frame views quickly
constexpr int kTubeSides = 10;                   // curves' tubes
constexpr int kMasterTubeSides = 6;              // 100s of thin masters: keep them light
constexpr double kRootShadeLength = 0.35;        // fraction of a strand darkened towards its root

std::size_t layerIndex(Layer layer) { return static_cast<std::size_t>(layer); }

/// A deterministic value in [-1, 1] per (wisp, channel): splitmix64 of the pair.
double wispNoise(std::int32_t wisp, std::uint64_t channel) {
  const auto id = static_cast<std::uint64_t>(static_cast<std::uint32_t>(wisp));
  std::uint64_t z = id * 0x9E3779B97F4A7C15ULL + channel * 0xD1B54A32D192ED03ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) / static_cast<double>(1ULL << 53) * 2.0 - 1.0;
}

unsigned char toByte(double channel) {
  return static_cast<unsigned char>(std::lround(std::clamp(channel, 0.0, 1.0) * 255.0));
}

void setColour(vtkProperty* property, const std::array<double, 3>& rgb) {
  property->SetColor(rgb[0], rgb[1], rgb[2]);
}

vtkSmartPointer<vtkActor> actorFor(vtkAlgorithmOutput* port) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(port);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

vtkSmartPointer<vtkActor> actorFor(vtkPolyData* polyData) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(polyData);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

/// A lit tube around `polyline`, or null when it has fewer than two points.
vtkSmartPointer<vtkActor> tubeActor(const std::vector<Eigen::Vector3d>& polyline, double radius,
                                    const std::array<double, 3>& rgb) {
  if (polyline.size() < 2) return nullptr;
  auto tube = vtkSmartPointer<vtkTubeFilter>::New();
  tube->SetInputData(toPolyData(polyline));
  tube->SetRadius(radius);
  tube->SetNumberOfSides(kTubeSides);
  tube->CappingOn();
  auto actor = actorFor(tube->GetOutputPort());
  auto* property = actor->GetProperty();
  setColour(property, rgb);
  property->SetInterpolationToPhong();
  property->SetAmbient(0.25);
  property->SetDiffuse(0.8);
  property->SetSpecular(0.5);
  property->SetSpecularPower(40.0);
  return actor;
}

/// The scalp faces of `head` (cell array `scalp` == 1) over the same points and normals.
vtkSmartPointer<vtkPolyData> scalpSubset(vtkPolyData* head) {
  auto* flags = vtkUnsignedCharArray::SafeDownCast(head->GetCellData()->GetArray("scalp"));
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  if (flags != nullptr) {
    auto iterator = vtk::TakeSmartPointer(head->GetPolys()->NewIterator());
    for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal(); iterator->GoToNextCell()) {
      if (flags->GetValue(iterator->GetCurrentCellId()) != 0) {
        polys->InsertNextCell(iterator->GetCurrentCell());
      }
    }
  }
  auto scalp = vtkSmartPointer<vtkPolyData>::New();
  scalp->SetPoints(head->GetPoints());
  scalp->GetPointData()->SetNormals(head->GetPointData()->GetNormals());
  scalp->SetPolys(polys);
  return scalp;
}

/// Adds what makes lines read as hair to member strands' polydata:
///  - `Normals`: the direction away from `centre`, made perpendicular to the strand tangent,
///    so the hair mass is shaded as a volume (lit on the side facing the light, darker beneath)
///    and the specular term draws a sheen band across it;
///  - `colours`: the hair colour with a per-wisp brightness and hue jitter, darkened towards the
///    root as a cheap stand-in for self-shadowing.
void addHairShading(vtkPolyData* strands, const Eigen::Vector3d& centre,
                    const HairSceneStyle& style) {
  const vtkIdType nPoints = strands->GetNumberOfPoints();
  auto* sArray = vtkFloatArray::SafeDownCast(strands->GetPointData()->GetArray("s"));
  auto* wispArray = vtkIntArray::SafeDownCast(strands->GetCellData()->GetArray("wisp"));
  auto normals = vtkSmartPointer<vtkFloatArray>::New();
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(nPoints);
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetName("colours");
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(nPoints);

  auto point = [&](vtkIdType id) {
    double p[3];
    strands->GetPoint(id, p);
    return Eigen::Vector3d(p[0], p[1], p[2]);
  };
  auto iterator = vtk::TakeSmartPointer(strands->GetLines()->NewIterator());
  for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal(); iterator->GoToNextCell()) {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    iterator->GetCurrentCell(n, ids);
    const std::int32_t wisp =
        wispArray != nullptr ? wispArray->GetValue(iterator->GetCurrentCellId()) : 0;
    const double brightness = 1.0 + style.hairVariation * wispNoise(wisp, 1);
    const double warmth = 0.08 * wispNoise(wisp, 2);  // shifts red against green and blue
    const Eigen::Vector3d tint(style.hair[0] * (1.0 + warmth), style.hair[1],
                               style.hair[2] * (1.0 - warmth));
    for (vtkIdType k = 0; k < n; ++k) {
      const Eigen::Vector3d p = point(ids[k]);
      Eigen::Vector3d tangent =
          point(ids[std::min(k + 1, n - 1)]) - point(ids[std::max(k - 1, vtkIdType{0})]);
      Eigen::Vector3d out = p - centre;
      if (tangent.squaredNorm() > 0.0) {
        tangent.normalize();
        out -= out.dot(tangent) * tangent;
      }
      const double length = out.norm();
      const Eigen::Vector3f normal =
          length > 0.0 ? Eigen::Vector3f((out / length).cast<float>()) : Eigen::Vector3f::UnitY();
      normals->SetTypedTuple(ids[k], normal.data());

      const double s = sArray != nullptr ? sArray->GetValue(ids[k]) : 1.0;
      const double t = std::clamp(s / kRootShadeLength, 0.0, 1.0);
      const double shade = style.rootShade + (1.0 - style.rootShade) * t * t * (3.0 - 2.0 * t);
      const unsigned char rgb[3] = {toByte(tint.x() * brightness * shade),
                                    toByte(tint.y() * brightness * shade),
                                    toByte(tint.z() * brightness * shade)};
      colours->SetTypedTuple(ids[k], rgb);
    }
  }
  strands->GetPointData()->SetNormals(normals);
  strands->GetPointData()->AddArray(colours);
}

struct ViewAxes {
  Eigen::Vector3d direction;  // from the camera towards the scene
  Eigen::Vector3d up;
};

std::optional<ViewAxes> viewAxes(const std::string& view) {
  if (view == "front") return ViewAxes{-Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY()};
  if (view == "side") return ViewAxes{-Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
  if (view == "back") return ViewAxes{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY()};
  if (view == "top") return ViewAxes{-Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ()};
  return std::nullopt;
}

}  // namespace

struct HairScene::Impl {
  HairSceneStyle style;
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkSmartPointer<vtkRenderer> overlay = vtkSmartPointer<vtkRenderer>::New();
  std::array<std::vector<vtkSmartPointer<vtkActor>>, kLayerCount> actors;
  std::vector<vtkSmartPointer<vtkActor>> ghosts;  ///< see-through copies of the curve actors
  vtkSmartPointer<vtkActor> occluder;  ///< depth-only head in the overlay, hides ghosts behind it
  std::array<bool, kLayerCount> visible{true, true, true, true, true};
  std::vector<Eigen::Vector3d> framePoints;
  Box3 bounds;

  void add(Layer layer, const vtkSmartPointer<vtkActor>& actor) {
    if (!actor) return;
    actor->SetVisibility(visible[layerIndex(layer)] ? 1 : 0);
    renderer->AddActor(actor);
    actors[layerIndex(layer)].push_back(actor);
  }

  /// Adds a curve actor, and a faint copy in the overlay so the curve stays visible where hair
  /// or the head hides it (like an "in front" guide in a modelling tool).
  void addCurve(const vtkSmartPointer<vtkActor>& actor) {
    if (!actor) return;
    add(Layer::Curves, actor);
    auto ghost = vtkSmartPointer<vtkActor>::New();
    ghost->SetMapper(actor->GetMapper());
    ghost->GetProperty()->DeepCopy(actor->GetProperty());
    ghost->GetProperty()->SetOpacity(style.curveGhostOpacity);
    ghost->GetProperty()->SetSpecular(0.0);
    ghost->SetVisibility(visible[layerIndex(Layer::Curves)] ? 1 : 0);
    overlay->AddActor(ghost);
    ghosts.push_back(ghost);
  }

  void addFramePoints(const std::vector<Eigen::Vector3d>& points, std::size_t stride) {
    for (std::size_t i = 0; i < points.size(); i += stride) framePoints.push_back(points[i]);
    for (const auto& p : points) bounds.extend(p);
  }
};

HairScene::HairScene(const HairSceneStyle& style) : impl_(std::make_unique<Impl>()) {
  impl_->style = style;
  auto* renderer = impl_->renderer.Get();
  renderer->GradientBackgroundOn();
  renderer->SetBackground(style.backgroundBottom.data());
  renderer->SetBackground2(style.backgroundTop.data());
  renderer->UseFXAAOn();
  // A key light above and to the side, a soft fill and rim lights, all following the camera;
  // materials add a little ambient so the shadow side never goes black.
  renderer->AutomaticLightCreationOff();
  auto lights = vtkSmartPointer<vtkLightKit>::New();
  lights->SetKeyLightIntensity(0.85);
  lights->SetKeyLightElevation(45.0);
  lights->SetKeyLightAzimuth(20.0);
  lights->SetKeyToFillRatio(2.0);
  lights->SetKeyToHeadRatio(3.0);
  lights->SetKeyToBackRatio(3.0);
  lights->AddLightsToRenderer(renderer);

  // The overlay draws over the scene with its own depth buffer and the same camera and lights.
  auto* overlay = impl_->overlay.Get();
  overlay->SetLayer(1);
  overlay->InteractiveOff();
  overlay->SetActiveCamera(renderer->GetActiveCamera());
  overlay->AutomaticLightCreationOff();
  lights->AddLightsToRenderer(overlay);
}

HairScene::~HairScene() = default;

vtkRenderer* HairScene::renderer() const noexcept { return impl_->renderer.Get(); }

vtkRenderer* HairScene::overlayRenderer() const noexcept { return impl_->overlay.Get(); }

void HairScene::addToWindow(vtkRenderWindow* window) {
  window->SetNumberOfLayers(std::max(window->GetNumberOfLayers(), 2));
  window->AddRenderer(impl_->renderer);
  window->AddRenderer(impl_->overlay);
}

void HairScene::setResult(const PipelineResult& result) {
  auto& impl = *impl_;
  const auto& style = impl.style;
  for (auto& layer : impl.actors) {
    for (const auto& actor : layer) impl.renderer->RemoveActor(actor);
    layer.clear();
  }
  for (const auto& ghost : impl.ghosts) impl.overlay->RemoveActor(ghost);
  impl.ghosts.clear();
  if (impl.occluder) impl.overlay->RemoveActor(impl.occluder);
  impl.occluder = nullptr;
  impl.framePoints.clear();
  impl.bounds = Box3{};

  std::size_t totalPoints = 0;
  if (result.head) totalPoints += result.head->mesh().vertexCount();
  if (result.masters) totalPoints += result.masters->pointCount();
  if (result.members) totalPoints += result.members->pointCount();
  const std::size_t stride = std::max<std::size_t>(1, totalPoints / kMaxFramePoints);

  Eigen::Vector3d hairCentre = Eigen::Vector3d::Zero();
  if (result.head) {
    const HeadModel& head = *result.head;
    auto headData = toPolyData(head.mesh(), head.scalpFaces());
    auto headActor = actorFor(headData);
    auto* skin = headActor->GetProperty();
    setColour(skin, style.skin);
    skin->SetInterpolationToPhong();
    skin->SetAmbient(0.18);
    skin->SetDiffuse(0.85);
    skin->SetSpecular(0.12);
    skin->SetSpecularPower(20.0);
    impl.add(Layer::Head, headActor);

    auto scalpActor = actorFor(scalpSubset(headData));
    // Drawn over the coincident head faces (VTK resolves coincident topology by polygon offset
    // by default), so hiding it shows the skin beneath.
    scalpActor->GetMapper()->SetRelativeCoincidentTopologyPolygonOffsetParameters(-1.0, -2.0);
    auto* scalp = scalpActor->GetProperty();
    setColour(scalp, style.scalp);
    scalp->SetInterpolationToPhong();
    scalp->SetAmbient(0.18);
    scalp->SetDiffuse(0.85);
    scalp->SetSpecular(0.05);
    impl.add(Layer::Scalp, scalpActor);

    // The overlay's copy of the head writes depth but (nearly) no colour, so the curve ghosts
    // show through hair but not through the head. VTK blends every pass with the source alpha
    // and discards fragments of alpha 0, hence the tiny alpha rather than zero.
    impl.occluder = actorFor(headData);
    impl.occluder->GetShaderProperty()->AddFragmentShaderReplacement(
        "//VTK::Light::Impl", true,
        "//VTK::Light::Impl\n  gl_FragData[0] = vec4(0.0, 0.0, 0.0, 0.001);\n", false);
    impl.occluder->SetVisibility(impl.visible[layerIndex(Layer::Head)] ? 1 : 0);
    impl.overlay->AddActor(impl.occluder);

    impl.addFramePoints(head.mesh().vertices, stride);
    // The scalp centroid, lowered to the bottom of the scalp: roughly the middle of the skull.
    hairCentre = head.scalpCentroid();
    hairCentre.y() = head.scalpBounds().min.y();
  }

  if (result.members && result.members->strandCount() > 0) {
    auto members = toPolyData(*result.members);
    addHairShading(members, hairCentre, style);
    auto actor = actorFor(members);
    auto* mapper = actor->GetMapper();
    mapper->ScalarVisibilityOn();
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray("colours");
    mapper->SetColorModeToDirectScalars();
    auto* hair = actor->GetProperty();
    hair->SetLineWidth(static_cast<float>(style.memberLineWidth));
    hair->SetAmbient(0.3);
    hair->SetDiffuse(0.85);
    hair->SetSpecular(0.35);
    hair->SetSpecularPower(30.0);
    hair->SetSpecularColor(1.0, 0.93, 0.85);
    impl.add(Layer::Members, actor);
    impl.addFramePoints(result.members->points, stride);
  }

  if (result.masters && result.masters->strandCount() > 0) {
    auto tube = vtkSmartPointer<vtkTubeFilter>::New();
    tube->SetInputData(toPolyData(*result.masters));
    tube->SetRadius(style.masterTubeRadius);
    tube->SetNumberOfSides(kMasterTubeSides);
    auto actor = actorFor(tube->GetOutputPort());
    auto* master = actor->GetProperty();
    setColour(master, style.master);
    master->SetInterpolationToPhong();
    master->SetAmbient(0.2);
    master->SetDiffuse(0.85);
    master->SetSpecular(0.4);
    master->SetSpecularPower(30.0);
    impl.add(Layer::Masters, actor);
    impl.addFramePoints(result.masters->points, stride);
  }

  if (result.curves) {
    for (const CurveGeometry& curve : *result.curves) {
      switch (curve.type) {
        case CurveType::Straight:
          impl.addCurve(tubeActor(curve.points, style.curveTubeRadius, style.straightCurve));
          break;
        case CurveType::Ponytail: {
          impl.addCurve(tubeActor(curve.points, style.curveTubeRadius, style.ponytailCurve));
          std::vector<Eigen::Vector3d> loop = curve.circle;
          if (loop.size() >= 3) loop.push_back(loop.front());
          impl.addCurve(tubeActor(loop, style.curveTubeRadius, style.ponytailCurve));
          auto sphere = vtkSmartPointer<vtkSphereSource>::New();
          sphere->SetCenter(curve.tiePoint.data());
          sphere->SetRadius(style.tieSphereRadius);
          sphere->SetThetaResolution(24);
          sphere->SetPhiResolution(16);
          auto tie = actorFor(sphere->GetOutputPort());
          setColour(tie->GetProperty(), style.ponytailCurve);
          tie->GetProperty()->SetInterpolationToPhong();
          tie->GetProperty()->SetSpecular(0.5);
          tie->GetProperty()->SetSpecularPower(40.0);
          impl.addCurve(tie);
          impl.bounds.extend(curve.tiePoint);
          impl.addFramePoints(loop, 1);
          break;
        }
        case CurveType::Curl:
          impl.addCurve(tubeActor(curve.points, style.curveTubeRadius, style.curlCurve));
          impl.addCurve(tubeActor(curve.wavy, style.wavyTubeRadius, style.curlCurve));
          impl.addFramePoints(curve.wavy, 1);
          break;
      }
      impl.addFramePoints(curve.points, 1);
    }
  }
}

Expected<void> HairScene::setView(const std::string& view) {
  const auto axes = viewAxes(view);
  if (!axes) {
    return makeError(ErrorCode::BadParameter,
                     "view: must be front, side, back or top, got '" + view + "'");
  }
  auto& impl = *impl_;
  vtkCamera* camera = impl.renderer->GetActiveCamera();
  camera->ParallelProjectionOff();
  const Eigen::Vector3d d = axes->direction;
  const Eigen::Vector3d up = axes->up;
  const Eigen::Vector3d right = d.cross(up);

  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double distance = 1.0;
  if (!impl.framePoints.empty()) {
    // Centre the view on the middle of the projected extent, then back off until every frame
    // point p satisfies |x| <= (D - z) tan(θ/2) aspect and |y| <= (D - z) tan(θ/2), where
    // (x, y, z) are p's right, up and towards-camera offsets from the target.
    const Eigen::Vector3d c = impl.bounds.center();
    double xMin = 1e300, xMax = -1e300, yMin = 1e300, yMax = -1e300;
    for (const auto& p : impl.framePoints) {
      const Eigen::Vector3d rel = p - c;
      xMin = std::min(xMin, rel.dot(right));
      xMax = std::max(xMax, rel.dot(right));
      yMin = std::min(yMin, rel.dot(up));
      yMax = std::max(yMax, rel.dot(up));
    }
    target = c + 0.5 * (xMin + xMax) * right + 0.5 * (yMin + yMax) * up;

    double aspect = 4.0 / 3.0;
    const int* size = impl.renderer->GetSize();
    if (size != nullptr && size[0] > 0 && size[1] > 0) {
      aspect = static_cast<double>(size[0]) / static_cast<double>(size[1]);
    }
    const double tanHalf = std::tan(0.5 * camera->GetViewAngle() * M_PI / 180.0) / kFrameMargin;
    distance = 0.0;
    for (const auto& p : impl.framePoints) {
      const Eigen::Vector3d rel = p - target;
      const double z = -rel.dot(d);
      distance = std::max(distance, z + std::abs(rel.dot(up)) / tanHalf);
      distance = std::max(distance, z + std::abs(rel.dot(right)) / (tanHalf * aspect));
    }
    distance = std::max(distance, 1e-3);
  }
  const Eigen::Vector3d position = target - distance * d;
  camera->SetFocalPoint(target.data());
  camera->SetPosition(position.data());
  camera->SetViewUp(up.data());
  impl.renderer->ResetCameraClippingRange();
  return {};
}

void HairScene::setLayerVisible(Layer layer, bool visible) {
  impl_->visible[layerIndex(layer)] = visible;
  for (const auto& actor : impl_->actors[layerIndex(layer)]) actor->SetVisibility(visible ? 1 : 0);
  if (layer == Layer::Curves) {
    for (const auto& ghost : impl_->ghosts) ghost->SetVisibility(visible ? 1 : 0);
  }
  if (layer == Layer::Head && impl_->occluder) impl_->occluder->SetVisibility(visible ? 1 : 0);
}

bool HairScene::layerVisible(Layer layer) const { return impl_->visible[layerIndex(layer)]; }

Box3 HairScene::bounds() const { return impl_->bounds; }

int HairScene::actorCount(Layer layer) const {
  return static_cast<int>(impl_->actors[layerIndex(layer)].size());
}

}  // namespace hf::widgets
