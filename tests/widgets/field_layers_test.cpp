// SPDX-License-Identifier: GPL-3.0-or-later
// Field layers on real fields from the core pipeline. Counts and streamlines are computed without
// a render window, so these tests need no OpenGL context (StreamlinesRenderAsTubes alone renders,
// and skips without an X display).
#include "hf/widgets/field_layers.h"

#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hf/pipeline.h"
#include "support/builders.h"

namespace {

using hf::VectorField;
using hf::widgets::FieldLayer;
using hf::widgets::FieldLayers;
using hf::widgets::GlyphMode;
using hf::widgets::SeedMode;

constexpr double kStop = 0.05;               // the documents' growth.stop
constexpr double kPointTolerance = 1e-5;     // float points in VTK, metres
constexpr double kAlignedFraction = 0.95;    // streamline segments that must follow v(p)

struct FieldCase {
  std::shared_ptr<const VectorField> field;
  std::vector<Eigen::Vector3d> roots;
  std::vector<Eigen::Vector3d> colours;
  std::shared_ptr<const hf::StrandSet> masters;  ///< grown from `roots`, in root order
  std::shared_ptr<const hf::HeadSamples> samples;
  hf::GrowOptions grow;
  std::shared_ptr<const hf::StrandSet> grownMasters;  ///< before curl and edits
};

FieldCase runPipeline(std::vector<hf::HairCurve> curves) {
  hf::Pipeline pipeline;
  const std::size_t curveCount = curves.size();
  auto result = pipeline.run(hf::test::documentWith(std::move(curves), 20, 5), ".");
  EXPECT_TRUE(result.has_value());
  if (!result.has_value()) return {};
  FieldCase out{result.value().field, result.value().regions->centres, {},
                result.value().masters, result.value().samples, result.value().grow,
                result.value().grownMasters};
  for (std::size_t c = 0; c < curveCount; ++c) {
    out.colours.emplace_back(c % 2 == 0 ? 0.0 : 1.0, 0.8, c % 2 == 0 ? 1.0 : 0.1);
  }
  return out;
}

/// One falling curve at the back of the mannequin head, shared by the tests.
const FieldCase& oneCurve() {
  static const FieldCase field =
      runPipeline({hf::test::fallingCurve(*hf::test::mannequinHeadModel(), 0.0)});
  return field;
}

/// Two falling curves (back and left), a different field on the same head.
const FieldCase& twoCurves() {
  static const FieldCase field =
      runPipeline({hf::test::fallingCurve(*hf::test::mannequinHeadModel(), 0.0),
                   hf::test::fallingCurve(*hf::test::mannequinHeadModel(), 90.0, 10.0, 0.2)});
  return field;
}

void setCase(FieldLayers& layers, const FieldCase& c) {
  layers.setGrowth(c.samples, c.grow);
  layers.setField(c.field, kStop, c.roots, c.colours);
}

double magnitude(const VectorField& field, std::size_t node) {
  return field.vectors[node].cast<double>().norm();
}

struct NodeCounts {
  int strong = 0;  // reached, |v| >= stop: glyphs
  int weak = 0;    // reached, |v| < stop: grey points
};

/// Counts sampled nodes (i, j, k) with `pick(i, j, k)`, independently of the layer's loops.
template <class Pick>
NodeCounts countNodes(const VectorField& field, Pick pick) {
  NodeCounts e;
  const auto& dims = field.grid.dims;
  for (int k = 0; k < dims[2]; ++k) {
    for (int j = 0; j < dims[1]; ++j) {
      for (int i = 0; i < dims[0]; ++i) {
        if (!pick(i, j, k)) continue;
        const auto node = static_cast<std::size_t>(field.grid.index(i, j, k));
        if (field.hops[node] < 0) continue;
        (magnitude(field, node) < kStop ? e.weak : e.strong) += 1;
      }
    }
  }
  return e;
}

NodeCounts latticeNodes(const VectorField& field, int stride) {
  return countNodes(field, [&](int i, int j, int k) {
    return i % stride == 0 && j % stride == 0 && k % stride == 0;
  });
}

NodeCounts planeNodes(const VectorField& field, int axis, int plane) {
  return countNodes(field, [&](int i, int j, int k) {
    const std::array<int, 3> ijk{i, j, k};
    return ijk[static_cast<std::size_t>(axis)] == plane;
  });
}

int constrainedNodes(const VectorField& field) {
  return static_cast<int>(std::count_if(field.constrained.begin(), field.constrained.end(),
                                        [](std::uint8_t c) { return c != 0; }));
}

int visibleProps(vtkRenderer* renderer) {
  int count = 0;
  vtkPropCollection* props = renderer->GetViewProps();
  props->InitTraversal();
  while (vtkProp* prop = props->GetNextProp()) count += prop->GetVisibility();
  return count;
}

bool insideGrid(const hf::Grid& grid, const Eigen::Vector3d& p, double slack = kPointTolerance) {
  const Eigen::Vector3d lo = grid.origin.array() - slack;
  const Eigen::Vector3d hi = grid.extent().array() + slack;
  return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
}

double polylineLength(const std::vector<Eigen::Vector3d>& line) {
  double length = 0.0;
  for (std::size_t k = 1; k < line.size(); ++k) length += (line[k] - line[k - 1]).norm();
  return length;
}

/// A node deep inside the head: every node within `cells` of it is blocked.
Eigen::Vector3d deepInsideHead(const VectorField& field, int cells) {
  const auto& dims = field.grid.dims;
  for (int k = cells; k < dims[2] - cells; ++k) {
    for (int j = cells; j < dims[1] - cells; ++j) {
      for (int i = cells; i < dims[0] - cells; ++i) {
        bool allBlocked = true;
        for (int dk = -cells; dk <= cells && allBlocked; ++dk) {
          for (int dj = -cells; dj <= cells && allBlocked; ++dj) {
            for (int di = -cells; di <= cells && allBlocked; ++di) {
              const auto node = static_cast<std::size_t>(field.grid.index(i + di, j + dj, k + dk));
              allBlocked = field.hops[node] == VectorField::kBlocked;
            }
          }
        }
        if (allBlocked) return field.grid.position(i, j, k);
      }
    }
  }
  ADD_FAILURE() << "no node deep inside the head";
  return Eigen::Vector3d::Zero();
}

}  // namespace

TEST(FieldLayers, StartsHiddenAndEmpty) {
  FieldLayers layers;
  for (int l = 0; l < hf::widgets::kFieldLayerCount; ++l) {
    EXPECT_FALSE(layers.layerVisible(static_cast<FieldLayer>(l)));
  }
  EXPECT_EQ(layers.glyphMode(), GlyphMode::Subsampled);
  EXPECT_EQ(layers.seedMode(), SeedMode::Widget);
  EXPECT_EQ(layers.glyphCount(), 0);
  EXPECT_EQ(layers.constraintArrowCount(), 0);
  EXPECT_EQ(layers.weakNodeCount(), 0);
  EXPECT_EQ(layers.streamlineCount(), 0);

  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  layers.attach(renderer);
  // Constraints, glyphs, the newest layer, the slice outline, weak nodes, streamlines and the
  // colour bar.
  EXPECT_EQ(renderer->GetViewProps()->GetNumberOfItems(), 7);
  EXPECT_EQ(visibleProps(renderer), 0);
}

TEST(FieldLayers, ConstraintArrowsOnePerConstrainedNode) {
  const auto& c = oneCurve();
  ASSERT_TRUE(c.field);
  FieldLayers layers;
  setCase(layers, c);
  const int expected = constrainedNodes(*c.field);
  EXPECT_GT(expected, 0);
  EXPECT_EQ(layers.constraintArrowCount(), expected);
}

TEST(FieldLayers, SubsampledGlyphsAreReachedStrongNodesOfTheStrideLattice) {
  const auto& c = oneCurve();
  ASSERT_TRUE(c.field);
  FieldLayers layers;
  setCase(layers, c);
  EXPECT_EQ(layers.stride(), 4);
  for (const int stride : {4, 3, 1}) {
    layers.setStride(stride);
    const NodeCounts e = latticeNodes(*c.field, stride);
    EXPECT_GT(e.strong, 0) << "stride " << stride;
    EXPECT_EQ(layers.glyphCount(), e.strong) << "stride " << stride;
    EXPECT_EQ(layers.weakNodeCount(), e.weak) << "stride " << stride;
  }
  layers.setStride(0);  // clamped
  EXPECT_EQ(layers.stride(), 1);
}

TEST(FieldLayers, SliceGlyphsAreReachedStrongNodesOfThePlane) {
  const auto& c = oneCurve();
  ASSERT_TRUE(c.field);
  const auto& dims = c.field->grid.dims;
  FieldLayers layers;
  setCase(layers, c);
  layers.setGlyphMode(GlyphMode::Slice);
  EXPECT_EQ(layers.glyphMode(), GlyphMode::Slice);
  EXPECT_EQ(layers.sliceAxis(), 0);
  for (const int axis : {0, 1, 2}) {
    for (const double fraction : {0.5, 0.3, 0.0, 1.0}) {
      layers.setSlice(axis, fraction);
      const int plane = static_cast<int>(std::lround(fraction * (dims[axis] - 1)));
      EXPECT_EQ(layers.sliceAxis(), axis);
      EXPECT_EQ(layers.sliceIndex(), plane);
      const NodeCounts e = planeNodes(*c.field, axis, plane);
      EXPECT_EQ(layers.glyphCount(), e.strong) << "axis " << axis << " fraction " << fraction;
      EXPECT_EQ(layers.weakNodeCount(), e.weak) << "axis " << axis << " fraction " << fraction;
    }
  }
  // A sagittal slice through the head has field around it and skips the head itself.
  layers.setSlice(0, 0.5);
  EXPECT_GT(layers.glyphCount(), 0);
  const NodeCounts e = planeNodes(*c.field, 0, layers.sliceIndex());
  const int planeNodesTotal = dims[1] * dims[2];
  EXPECT_LT(e.strong + e.weak, planeNodesTotal);  // blocked nodes are not drawn
  layers.setSlice(0, 7.0);                         // clamped to the last plane
  EXPECT_EQ(layers.sliceIndex(), dims[0] - 1);
}

TEST(FieldLayers, WeakNodesAreReachedNodesBelowStop) {
  const auto& c = oneCurve();
  ASSERT_TRUE(c.field);
  FieldLayers layers;
  layers.setStride(2);
  setCase(layers, c);
  const NodeCounts e = latticeNodes(*c.field, 2);
  EXPECT_GT(e.weak, 0);
  EXPECT_EQ(layers.weakNodeCount(), e.weak);

  // A higher stop turns glyphs into weak nodes; together they stay the reached lattice nodes.
  layers.setField(c.field, 0.5, c.roots, c.colours);
  EXPECT_GT(layers.weakNodeCount(), e.weak);
  EXPECT_EQ(layers.glyphCount() + layers.weakNodeCount(), e.strong + e.weak);
  layers.setField(c.field, 0.0, c.roots, c.colours);
  EXPECT_EQ(layers.weakNodeCount(), 0);
  EXPECT_EQ(layers.glyphCount(), e.strong + e.weak);
}

TEST(FieldLayers, RootStreamlinesStartAtEachRootAndFollowTheField) {
  const auto& c = oneCurve();
  ASSERT_TRUE(c.field);
  const hf::Grid& grid = c.field->grid;
  FieldLayers layers;
  setCase(layers, c);
  layers.setSeedMode(SeedMode::WispRoots);
  EXPECT_EQ(layers.seedMode(), SeedMode::WispRoots);

  const int rootsInside = static_cast<int>(std::count_if(
      c.roots.begin(), c.roots.end(), [&](const Eigen::Vector3d& r) { return grid.contains(r); }));
  ASSERT_EQ(rootsInside, static_cast<int>(c.roots.size()));
  const auto lines = layers.streamlines();
  EXPECT_EQ(layers.streamlineCount(), static_cast<int>(lines.size()));
  // Forward only: at most one per root, and one for each root whose field is not below stop.
  ASSERT_EQ(lines.size(), c.roots.size());

  const double maxLength = (c.grow.maxNodes - 1) * c.grow.step;  // a master's longest
  int aligned = 0;
  int segments = 0;
  for (std::size_t r = 0; r < lines.size(); ++r) {
    const auto& line = lines[r];
    ASSERT_GE(line.size(), 2u);
    EXPECT_LT((line.front() - c.roots[r]).norm(), kPointTolerance) << "root " << r;
    EXPECT_LE(polylineLength(line), maxLength + kPointTolerance) << "root " << r;
    for (std::size_t k = 0; k + 1 < line.size(); ++k) {
      EXPECT_TRUE(insideGrid(grid, line[k + 1], kPointTolerance))
          << "root " << r << " point " << k + 1 << " of " << line.size() << " at " << line[k + 1].transpose();
      const Eigen::Vector3d mid = 0.5 * (line[k] + line[k + 1]);
      const Eigen::Vector3d v = c.field->sample(mid, hf::Sampling::Trilinear);
      aligned += (line[k + 1] - line[k]).dot(v) > 0.0 ? 1 : 0;
      ++segments;
    }
  }
  EXPECT_GE(aligned, kAlignedFraction * segments);
}

TEST(FieldLayers, RootStreamlinesAreTheMasters) {
  // Core's growth loop (equation (2) and the collision rule) traces them: from a root, the
  // streamline is that root's master, node for node.
  const auto& c = oneCurve();
  ASSERT_TRUE(c.field && c.grownMasters);
  ASSERT_EQ(c.grownMasters->strandCount(), c.roots.size());
  FieldLayers layers;
  setCase(layers, c);
  layers.setSeedMode(SeedMode::WispRoots);
  const auto lines = layers.streamlines();
  ASSERT_EQ(lines.size(), c.roots.size());
  for (std::size_t w = 0; w < lines.size(); ++w) {
    ASSERT_EQ(lines[w].size(), c.grownMasters->size(w)) << "wisp " << w;
    EXPECT_TRUE(std::equal(lines[w].begin(), lines[w].end(), c.grownMasters->begin(w))) << "wisp " << w;
  }
}

TEST(FieldLayers, NoStreamlinesWithoutTheHeadSamples) {
  const auto& c = oneCurve();
  FieldLayers layers;
  layers.setField(c.field, kStop, c.roots, c.colours);
  EXPECT_EQ(layers.streamlineCount(), 0);
  layers.setGrowth(c.samples, c.grow);
  EXPECT_GT(layers.streamlineCount(), 0);
}

/// Pixels of `window`'s image that differ from the white background; with HF_SCREENSHOT_DIR set,
/// the image is also written there as `name`.png (to look at).
int drawnPixels(vtkRenderWindow* window, const std::string& name) {
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->Update();
  vtkImageData* image = grab->GetOutput();
  const int* dims = image->GetDimensions();
  int drawn = 0;
  for (int y = 0; y < dims[1]; ++y) {
    for (int x = 0; x < dims[0]; ++x) {
      const auto* rgb = static_cast<const unsigned char*>(image->GetScalarPointer(x, y, 0));
      drawn += (rgb[0] < 250 || rgb[1] < 250 || rgb[2] < 250) ? 1 : 0;
    }
  }
  if (const char* dir = std::getenv("HF_SCREENSHOT_DIR")) {
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputConnection(grab->GetOutputPort());
    writer->SetFileName((std::filesystem::path(dir) / (name + ".png")).string().c_str());
    writer->Write();
  }
  return drawn;
}

TEST(FieldLayers, StreamlinesRenderAsTubes) {
  if (std::getenv("DISPLAY") == nullptr) GTEST_SKIP() << "no X display (run under xvfb-run)";
  const auto& c = oneCurve();
  FieldLayers layers;
  setCase(layers, c);
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkRenderWindow> window;
  window->OffScreenRenderingOn();
  window->SetSize(900, 700);
  window->AddRenderer(renderer);
  layers.attach(renderer);
  layers.setLayerVisible(FieldLayer::Streamlines, true);
  layers.setLayerVisible(FieldLayer::ColorBar, true);
  // From the head's left, the back (where the curve is) to the right.
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(1.0, 0.2, 0.0);
  camera->SetFocalPoint(0.0, 0.2, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  layers.setSeedMode(SeedMode::WispRoots);
  renderer->ResetCamera();
  const int roots = drawnPixels(window, "streamlines_roots");
  layers.setSeedMode(SeedMode::Widget);
  const int widget = drawnPixels(window, "streamlines_widget");
  // The colour bar alone draws a few thousand pixels; the tubes many more.
  EXPECT_GT(roots, 20000);
  EXPECT_GT(widget, 5000);
  EXPECT_TRUE(layers.lastError().empty()) << layers.lastError();
}

TEST(FieldLayers, WidgetStreamlinesStartInTheSeedSphereAndFollowIt) {
  const auto& c = oneCurve();
  ASSERT_TRUE(c.field);
  const hf::Grid& grid = c.field->grid;
  FieldLayers layers;
  setCase(layers, c);

  // The default centre is a constrained node; the radius a few cells.
  const Eigen::Vector3d start = layers.seedCentre();
  const std::int64_t node = hf::probeField(*c.field, start, hf::Sampling::Trilinear).node;
  ASSERT_GE(node, 0);
  EXPECT_NE(c.field->constrained[static_cast<std::size_t>(node)], 0);
  EXPECT_LT((grid.position(node) - start).norm(), kPointTolerance);
  const double radius = layers.seedRadius();
  EXPECT_GT(radius, grid.cell);
  EXPECT_LT(radius, 10.0 * grid.cell);

  auto startsNear = [&](const std::vector<std::vector<Eigen::Vector3d>>& lines,
                        const Eigen::Vector3d& centre) {
    return std::all_of(lines.begin(), lines.end(), [&](const auto& line) {
      return (line.front() - centre).norm() <= radius + kPointTolerance;
    });
  };
  const auto before = layers.streamlines();
  const int seeds = hf::widgets::FieldLayerStyle{}.streamlineSeeds;
  EXPECT_GT(static_cast<int>(before.size()), seeds);  // both ways from (nearly) every seed
  EXPECT_LE(static_cast<int>(before.size()), 2 * seeds);
  EXPECT_TRUE(startsNear(before, start));

  // Moved onto a root, 2 cells out of the head along the root's offset from the grid centre.
  const Eigen::Vector3d root = c.roots.front();
  const Eigen::Vector3d moved =
      root + 2.0 * grid.cell * (root - 0.5 * (grid.origin + grid.extent())).normalized();
  ASSERT_GT((moved - start).norm(), 2.0 * radius);
  layers.setSeedCentre(moved);
  EXPECT_LT((layers.seedCentre() - moved).norm(), kPointTolerance);
  const auto after = layers.streamlines();
  EXPECT_FALSE(after.empty());
  EXPECT_TRUE(startsNear(after, moved));
  EXPECT_FALSE(startsNear(after, start));

  // Deep inside the head the field is zero, so nothing is traced.
  layers.setSeedCentre(deepInsideHead(*c.field, 5));
  EXPECT_EQ(layers.streamlineCount(), 0);
  EXPECT_TRUE(layers.lastError().empty()) << layers.lastError();
}

TEST(FieldLayers, SetFieldRebuildsEveryCount) {
  const auto& a = oneCurve();
  const auto& b = twoCurves();
  ASSERT_TRUE(a.field && b.field);
  FieldLayers layers;
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  layers.attach(renderer);
  for (const FieldLayer layer : {FieldLayer::Constraints, FieldLayer::Glyphs,
                                 FieldLayer::WeakNodes, FieldLayer::Streamlines}) {
    layers.setLayerVisible(layer, true);
  }
  layers.setSeedMode(SeedMode::WispRoots);
  setCase(layers, a);
  EXPECT_EQ(layers.constraintArrowCount(), constrainedNodes(*a.field));
  EXPECT_EQ(layers.glyphCount(), latticeNodes(*a.field, 4).strong);
  const auto linesA = layers.streamlines();

  setCase(layers, b);
  ASSERT_NE(constrainedNodes(*a.field), constrainedNodes(*b.field));
  EXPECT_EQ(layers.constraintArrowCount(), constrainedNodes(*b.field));
  const NodeCounts e = latticeNodes(*b.field, 4);
  EXPECT_EQ(layers.glyphCount(), e.strong);
  EXPECT_EQ(layers.weakNodeCount(), e.weak);
  const auto linesB = layers.streamlines();
  EXPECT_EQ(linesB.size(), b.roots.size());
  // The second curve bends the field, so some root's streamline changes with it.
  ASSERT_EQ(linesA.size(), linesB.size());
  bool anyChanged = false;
  for (std::size_t r = 0; r < linesA.size(); ++r) {
    anyChanged = anyChanged || linesA[r].size() != linesB[r].size() ||
                 (linesA[r].back() - linesB[r].back()).norm() > kPointTolerance;
  }
  EXPECT_TRUE(anyChanged);

  layers.setField(nullptr, kStop, {}, {});
  EXPECT_EQ(layers.constraintArrowCount(), 0);
  EXPECT_EQ(layers.glyphCount(), 0);
  EXPECT_EQ(layers.weakNodeCount(), 0);
  EXPECT_EQ(layers.streamlineCount(), 0);
  EXPECT_EQ(visibleProps(renderer), 0);  // nothing to draw without a field
}

TEST(FieldLayers, LayerTogglesShowTheirActors) {
  const auto& c = oneCurve();
  ASSERT_TRUE(c.field);
  FieldLayers layers;
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  layers.attach(renderer);
  setCase(layers, c);
  EXPECT_EQ(visibleProps(renderer), 0);
  int shown = 0;
  for (int l = 0; l < hf::widgets::kFieldLayerCount; ++l) {
    layers.setLayerVisible(static_cast<FieldLayer>(l), true);
    EXPECT_TRUE(layers.layerVisible(static_cast<FieldLayer>(l)));
    EXPECT_EQ(visibleProps(renderer), ++shown);
  }
  layers.setLayerVisible(FieldLayer::Glyphs, false);
  EXPECT_FALSE(layers.layerVisible(FieldLayer::Glyphs));
  EXPECT_EQ(visibleProps(renderer), shown - 1);

  // Attaching elsewhere moves the props.
  auto other = vtkSmartPointer<vtkRenderer>::New();
  layers.attach(other);
  EXPECT_EQ(renderer->GetViewProps()->GetNumberOfItems(), 0);
  EXPECT_EQ(other->GetViewProps()->GetNumberOfItems(), 7);
  EXPECT_EQ(visibleProps(other), shown - 1);

  // Slice glyphs come with the slice plane's outline.
  layers.setLayerVisible(FieldLayer::Glyphs, true);
  layers.setGlyphMode(GlyphMode::Slice);
  EXPECT_EQ(visibleProps(other), shown + 1);
}
