// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/edits.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iostream>
#include <numbers>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "hf/constraints/curve_geometry.h"
#include "hf/io/document_io.h"
#include "hf/io/report.h"
#include "hf/pipeline.h"
#include "support/builders.h"

namespace hf {
namespace {

constexpr double kTol = 1e-9;

std::vector<Eigen::Vector3d> straightDown(int nodes) {
  std::vector<Eigen::Vector3d> s;
  for (int k = 0; k < nodes; ++k) s.emplace_back(0.1, 0.3 - 0.005 * k, 0.0);
  return s;
}

/// A horizontal stroke across the screen at the height of head-space point `at`.
Stroke horizontalStroke(const Camera& camera, const Eigen::Vector3d& at, double halfWidth) {
  const Eigen::Vector2d centre = projectToPixel(camera, at);
  return Stroke{camera, {centre - Eigen::Vector2d(halfWidth, 0), centre + Eigen::Vector2d(halfWidth, 0)}};
}

TEST(Edits, CutEndsTheStrandOnThePlaneAtItsFirstCrossing) {
  const auto strand = straightDown(40);
  const Camera cam = test::sideCamera();
  const auto plane = cutPlaneOf(horizontalStroke(cam, Eigen::Vector3d(0.1, 0.2123, 0.0), 80));
  ASSERT_TRUE(plane.has_value());
  const auto cut = cutStrand(strand, *plane);
  ASSERT_TRUE(cut.has_value());
  EXPECT_NEAR(plane->normal.dot(cut->back() - plane->eye), 0.0, 1e-9);  // the end is on the plane
  EXPECT_NEAR(cut->back().y(), 0.2123, 1e-4);
  EXPECT_LT(cut->size(), strand.size());
  for (std::size_t k = 0; k + 1 < cut->size(); ++k) EXPECT_EQ((*cut)[k], strand[k]);
  // A stroke that misses the strand sideways does not cut it (the wedge bounds the plane).
  const auto wide = cutPlaneOf(horizontalStroke(cam, Eigen::Vector3d(0.1, 0.2123, 0.3), 20));
  EXPECT_FALSE(cutStrand(strand, *wide).has_value());
}

TEST(Edits, DragMovesTheGrabbedNodeByVAndTheRootByNothing) {
  const auto strand = straightDown(21);  // nodes 0..20, n = 20
  const Eigen::Vector3d v(0.0, 0.0, 0.03);
  const auto dragged = dragStrand(strand, 5, v);
  EXPECT_EQ(dragged[0], strand[0]);
  EXPECT_NEAR((dragged[5] - strand[5] - v).norm(), 0.0, kTol);
  EXPECT_NEAR((dragged[2] - strand[2] - (2.0 / 5.0) * v).norm(), 0.0, kTol);       // (k/i) v
  EXPECT_NEAR((dragged[12] - strand[12] - (8.0 / 15.0) * v).norm(), 0.0, kTol);    // ((n-k)/(n-i)) v
  EXPECT_NEAR((dragged[20] - strand[20]).norm(), 0.0, kTol);
  // Grabbed near the end: every node moves by (k/n) v, the end by v.
  const auto end = dragStrand(strand, 19, v);
  EXPECT_NEAR((end[20] - strand[20] - v).norm(), 0.0, kTol);
  EXPECT_NEAR((end[10] - strand[10] - 0.5 * v).norm(), 0.0, kTol);
}

struct EditedStyle {
  std::shared_ptr<const HeadModel> head = test::mannequinHeadModel();
  HairstyleDocument doc = test::documentWith({test::fallingCurve(*head, 0), test::fallingCurve(*head, 90),
                                              test::fallingCurve(*head, -90)},
                                             40, 10);
  Pipeline pipeline;
  PipelineResult base = pipeline.run(doc, ".").value();

  /// The longest master among the first wisps, a good candidate for editing.
  std::int32_t longWisp() const {
    std::size_t best = 0;
    for (std::size_t w = 0; w < base.masters->strandCount(); ++w) {
      if (base.masters->size(w) > base.masters->size(best)) best = w;
    }
    return static_cast<std::int32_t>(best);
  }
};

void expectOnlyTheseWispsChanged(const PipelineResult& before, const PipelineResult& after,
                                 const std::vector<std::int32_t>& wisps) {
  for (std::size_t w = 0; w < before.masters->strandCount(); ++w) {
    const bool selected = std::find(wisps.begin(), wisps.end(), static_cast<std::int32_t>(w)) != wisps.end();
    const std::vector<Eigen::Vector3d> a(before.masters->begin(w), before.masters->begin(w) + before.masters->size(w));
    const std::vector<Eigen::Vector3d> b(after.masters->begin(w), after.masters->begin(w) + after.masters->size(w));
    if (!selected) {
      EXPECT_EQ(a, b) << "wisp " << w;
    }
    EXPECT_EQ(a.front(), b.front()) << "roots stay where they were";
  }
  // Members of untouched wisps are the same strands.
  std::size_t same = 0, total = 0;
  for (std::size_t s = 0; s < after.members->strandCount(); ++s) {
    if (std::find(wisps.begin(), wisps.end(), after.members->wisp[s]) != wisps.end()) continue;
    ++total;
    same += after.members->size(s) == before.members->size(s) &&
                    std::equal(after.members->begin(s), after.members->begin(s) + after.members->size(s), before.members->begin(s))
                ? 1
                : 0;
  }
  EXPECT_EQ(same, total);
  EXPECT_EQ(after.members->strandCount(), before.members->strandCount());
}

void expectNothingInside(const PipelineResult& r) {
  for (const StrandSet* set : {r.masters.get(), r.members.get()}) {
    for (std::size_t s = 0; s < set->strandCount(); ++s) {
      for (std::size_t k = 1; k < set->size(s); ++k) ASSERT_FALSE(r.head->inside(set->begin(s)[k])) << s << "/" << k;
    }
  }
}

TEST(Edits, PipelineCutShortensOnlyTheSelectedWispAndItsMembers) {
  EditedStyle style;
  const std::int32_t w = style.longWisp();
  const auto& master = *style.base.masters;
  const Eigen::Vector3d middle = master.begin(static_cast<std::size_t>(w))[master.size(static_cast<std::size_t>(w)) / 2];
  Camera cam = test::sideCamera();
  cam.position = middle + Eigen::Vector3d(0.0, 0.0, 0.8);
  cam.focalPoint = middle;
  WispEdit cut;
  cut.type = EditType::Cut;
  cut.wisps = {w};
  cut.stroke = horizontalStroke(cam, middle, 60);
  style.doc.edits = {cut};
  const auto r = style.pipeline.run(style.doc, ".");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  ASSERT_TRUE(r->editReports->at(0).applied) << r->editReports->at(0).message;
  const auto n = r->masters->size(static_cast<std::size_t>(w));
  EXPECT_LT(n, master.size(static_cast<std::size_t>(w)));
  EXPECT_EQ(r->masters->stop[static_cast<std::size_t>(w)], StopReason::Cut);
  const auto plane = cutPlaneOf(cut.stroke).value();
  EXPECT_NEAR(plane.normal.dot(r->masters->begin(static_cast<std::size_t>(w))[n - 1] - plane.eye), 0.0, 1e-9);
  for (std::size_t s = 0; s < r->members->strandCount(); ++s) {
    if (r->members->wisp[s] == w) {
      EXPECT_LE(r->members->size(s), n);
    }
  }
  expectOnlyTheseWispsChanged(style.base, *r, {w});
  expectNothingInside(*r);
}

TEST(Edits, PipelineCurlDragAndRegenerate) {
  EditedStyle style;
  const std::int32_t w = style.longWisp();
  const auto wi = static_cast<std::size_t>(w);
  // Curl with a wavy stroke of amplitude 40 px and period 120 px, seen from the side.
  Camera cam = test::sideCamera();
  const Eigen::Vector3d mid = style.base.masters->begin(wi)[style.base.masters->size(wi) / 2];
  cam.position = mid + Eigen::Vector3d(0.6, 0.0, 0.0);
  cam.focalPoint = mid;
  Stroke wave{cam, {}};
  for (int i = 0; i <= 60; ++i) wave.points.emplace_back(300 + 40 * std::sin(2 * std::numbers::pi * i / 20.0), 100 + 6.0 * i);
  WispEdit curl;
  curl.type = EditType::Curl;
  curl.wisps = {w};
  curl.stroke = wave;
  style.doc.edits = {curl};
  auto r = style.pipeline.run(style.doc, ".");
  ASSERT_TRUE(r.has_value());
  ASSERT_TRUE(r->editReports->at(0).applied) << r->editReports->at(0).message;
  const auto fit = fitCurl(resampleCurve(unprojectAtDepth(wave, mid), 0.001, 1), 0.004).value();
  double maxOffset = 0.0;
  for (std::size_t k = 0; k < r->masters->size(wi); ++k) {
    maxOffset = std::max(maxOffset, (r->masters->begin(wi)[k] - style.base.masters->begin(wi)[k]).norm());
  }
  EXPECT_NEAR(maxOffset, 2.0 * fit.curl.amplitude, 0.25 * fit.curl.amplitude);  // helix of radius A about an axis A away
  expectOnlyTheseWispsChanged(style.base, *r, {w});
  expectNothingInside(*r);

  // Drag the middle node 2 cm outward: it moves by v (unless pushed out), the root stays.
  WispEdit drag;
  drag.type = EditType::Drag;
  drag.wisps = {w};
  drag.node = static_cast<std::int32_t>(style.base.masters->size(wi) / 2);
  drag.translation = Eigen::Vector3d(0.0, 0.0, -0.02);
  style.doc.edits = {drag};
  r = style.pipeline.run(style.doc, ".");
  ASSERT_TRUE(r->editReports->at(0).applied);
  const std::size_t i = static_cast<std::size_t>(drag.node);
  EXPECT_NEAR((r->masters->begin(wi)[i] - style.base.masters->begin(wi)[i] - drag.translation).norm(), 0.0, 2e-3);
  expectOnlyTheseWispsChanged(style.base, *r, {w});
  expectNothingInside(*r);

  // Re-generate two wisps from a new curve: only they change.
  WispEdit regrow;
  regrow.type = EditType::Regenerate;
  regrow.wisps = {0, 1};
  regrow.curves = {test::fallingCurve(*style.head, 45, 40, 0.05)};
  style.doc.edits = {regrow};
  r = style.pipeline.run(style.doc, ".");
  ASSERT_TRUE(r->editReports->at(0).applied) << r->editReports->at(0).message;
  expectOnlyTheseWispsChanged(style.base, *r, {0, 1});
  expectNothingInside(*r);
}

/// The helix a curled straight strand winds around (§2.1.3, equation (4)).
struct Helix {
  double radius = 0.0;  ///< metres: A
  double turns = 0.0;   ///< full turns from the root to the end: P times the strand's length
};

/// Measures the helix of `curled` about `straight`, without knowing the node frames: the node
/// offsets, in the plane across the strand, lie on a circle (Kåsa's least-squares fit of
/// x² + y² = 2ax + 2by + c gives its centre and radius), and the unwrapped angle about that
/// centre counts the turns.
Helix measureHelix(const std::vector<Eigen::Vector3d>& straight,
                   const std::vector<Eigen::Vector3d>& curled) {
  const Eigen::Vector3d axis = (straight.back() - straight.front()).normalized();
  const Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
  std::vector<Eigen::Vector2d> offsets;
  for (std::size_t k = 0; k < straight.size(); ++k) {
    const Eigen::Vector3d d = curled[k] - straight[k];
    offsets.emplace_back(d.dot(u), d.dot(v));
  }
  Eigen::MatrixXd M(static_cast<Eigen::Index>(offsets.size()), 3);
  Eigen::VectorXd r(M.rows());
  for (Eigen::Index k = 0; k < M.rows(); ++k) {
    const Eigen::Vector2d& q = offsets[static_cast<std::size_t>(k)];
    M.row(k) << 2.0 * q.x(), 2.0 * q.y(), 1.0;
    r(k) = q.squaredNorm();
  }
  const Eigen::Vector3d abc = M.colPivHouseholderQr().solve(r);
  const Eigen::Vector2d centre = abc.head<2>();
  Helix helix;
  helix.radius = std::sqrt(abc.z() + centre.squaredNorm());
  double angle = 0.0;
  for (std::size_t k = 1; k < offsets.size(); ++k) {
    const Eigen::Vector2d a = offsets[k - 1] - centre, b = offsets[k] - centre;
    // Each step turns by less than half a turn, so atan2's (-π, π] unwraps it.
    angle += std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
  }
  helix.turns = std::abs(angle) / (2.0 * std::numbers::pi);
  return helix;
}

TEST(Edits, CurlEditGivesTheStrokesPeriodAndAmplitude) {
  // A straight master of 100 nodes hanging 0.297 m beside a sphere head, clear of it so no node
  // is pushed out, seen from the front.
  const auto head = test::sphereHead();
  const HeadSamples samples(head, Grid::covering(head->scalpBounds(), 0.01, 0.15));
  EditContext context;
  context.samples = &samples;
  context.upTarget = Eigen::Vector3d(0.0, 0.25, 0.0);
  std::vector<Eigen::Vector3d> straight;
  for (int k = 0; k < 100; ++k) straight.emplace_back(0.3, 0.3 - 0.003 * k, 0.0);
  const double length = 0.003 * 99;
  StrandSet masters;
  masters.add(straight, 0, true, StopReason::MaxNodes);
  const Eigen::Vector3d middle = 0.5 * (straight.front() + straight.back());
  Camera camera;
  camera.position = middle + Eigen::Vector3d(0.0, 0.0, 0.6);
  camera.focalPoint = middle;

  constexpr double kStrokeTolerance = 0.05;  // relative: smoothing the stroke costs A about 2 %
  constexpr double kFitTolerance = 0.01;    // relative: the curl uses the fitted A and P as is
  struct Wave {
    double wavelength;  ///< metres on the strand's plane
    double amplitude;   ///< metres
  };
  for (const Wave wave : {Wave{0.04, 0.005}, Wave{0.025, 0.003}}) {
    SCOPED_TRACE(testing::Message() << "wavelength " << wave.wavelength << " m");
    // Four waves drawn down the strand's plane (the depth the edit unprojects the stroke to),
    // sampled every millimetre and projected to pixels.
    Stroke stroke{camera, {}};
    const double drawn = 4.0 * wave.wavelength;
    for (int i = 0; i <= 1000 * drawn; ++i) {
      const double s = 0.001 * i;
      const double across = wave.amplitude * std::sin(2.0 * std::numbers::pi * s / wave.wavelength);
      const Eigen::Vector3d p = middle + Eigen::Vector3d(across, 0.5 * drawn - s, 0.0);
      stroke.points.push_back(projectToPixel(camera, p));
    }
    WispEdit curl;
    curl.type = EditType::Curl;
    curl.wisps = {0};
    curl.stroke = stroke;
    const EditResult result = applyEdits(masters, {curl}, context);
    ASSERT_TRUE(result.reports.at(0).applied) << result.reports[0].message;
    EXPECT_TRUE(result.touched.at(0));
    const std::vector<Eigen::Vector3d> curled(result.masters.begin(0),
                                              result.masters.begin(0) + result.masters.size(0));
    ASSERT_EQ(curled.size(), straight.size());
    EXPECT_EQ(curled.front(), straight.front()) << "the root stays where it was";

    const Helix helix = measureHelix(straight, curled);
    const double frequency = helix.turns / length;  // P, 1/m
    EXPECT_NEAR(helix.radius, wave.amplitude, kStrokeTolerance * wave.amplitude);
    EXPECT_NEAR(frequency, 1.0 / wave.wavelength, kStrokeTolerance / wave.wavelength);
    // And exactly what the edit fitted to the stroke (as it unprojects and resamples it).
    const auto wavy = resampleCurve(unprojectAtDepth(stroke, middle), 0.001, 1);
    const auto fit = fitCurl(wavy, 0.004).value();
    EXPECT_NEAR(helix.radius, fit.curl.amplitude, kFitTolerance * fit.curl.amplitude);
    EXPECT_NEAR(frequency, fit.curl.frequency, kFitTolerance * fit.curl.frequency);
  }
}

TEST(Edits, EditsThatCannotApplyLeaveTheHairstyleAsItWas) {
  EditedStyle style;
  WispEdit none;
  none.type = EditType::Drag;
  none.translation = Eigen::Vector3d(0.01, 0, 0);
  WispEdit gone = none;
  gone.wisps = {400};
  WispEdit miss;
  miss.type = EditType::Cut;
  miss.wisps = {style.longWisp()};
  miss.stroke = horizontalStroke(test::sideCamera(), Eigen::Vector3d(0.0, 1.5, 0.0), 10);  // far above the head
  style.doc.edits = {none, gone, miss};
  const auto r = style.pipeline.run(style.doc, ".");
  ASSERT_TRUE(r.has_value());
  EXPECT_NE(r->editReports->at(0).message.find("edits[0]: selects no wisp"), std::string::npos);
  EXPECT_NE(r->editReports->at(1).message.find("wisp 400 does not exist"), std::string::npos);
  EXPECT_NE(r->editReports->at(2).message.find("crosses none of the selected masters"), std::string::npos);
  for (const auto& report : *r->editReports) EXPECT_FALSE(report.applied);
  EXPECT_EQ(r->masters->points, style.base.masters->points);
  EXPECT_EQ(r->members->points, style.base.members->points);
}

TEST(Edits, ReplayFromASavedDocumentGivesIdenticalStrands) {
  EditedStyle style;
  WispEdit drag;
  drag.type = EditType::Drag;
  drag.wisps = {style.longWisp(), 3};
  drag.node = 6;
  drag.translation = Eigen::Vector3d(0.01, -0.005, 0.0);
  style.doc.edits = {drag};
  const auto live = style.pipeline.run(style.doc, ".");
  const auto saved = parseDocument(formatDocument(style.doc));
  ASSERT_TRUE(saved.has_value()) << saved.error().message;
  Pipeline fresh;
  const auto replayed = fresh.run(*saved, ".");
  ASSERT_TRUE(live && replayed);
  EXPECT_EQ(live->allStrands().points, replayed->allStrands().points);
}

}  // namespace
}  // namespace hf

namespace hf {
namespace {

// The Fig. 13 examples (data/styles/fig13_*.json): each edit applies, changes only the masters
// of the wisps it names, keeps every root, and leaves none of their nodes inside the head.
TEST(Edits, TheFig13ExamplesEditOnlyTheirWisps) {
  for (const char* name : {"cut", "curl", "drag", "regenerate"}) {
    SCOPED_TRACE(name);
    auto document = readDocument(test::dataPath(std::string("styles/fig13_") + name + ".json"));
    ASSERT_TRUE(document.has_value()) << document.error().message;
    ASSERT_EQ(document->edits.size(), 1U);
    Pipeline pipeline;
    auto after = pipeline.run(*document, test::dataPath("styles"));
    ASSERT_TRUE(after.has_value()) << after.error().message;
    ASSERT_TRUE((*after->editReports)[0].applied) << (*after->editReports)[0].message;
    document->edits[0].enabled = false;
    auto before = pipeline.run(*document, test::dataPath("styles"));
    ASSERT_TRUE(before.has_value()) << before.error().message;

    const auto& named = document->edits[0].wisps;
    const StrandSet& a = *after->masters;
    const StrandSet& b = *before->masters;
    ASSERT_EQ(a.strandCount(), b.strandCount());
    std::size_t changed = 0;
    for (std::size_t i = 0; i < a.strandCount(); ++i) {
      EXPECT_EQ(a.begin(i)[0], b.begin(i)[0]) << "root of master " << i;
      const bool same = a.size(i) == b.size(i) && std::equal(a.begin(i), a.begin(i) + a.size(i), b.begin(i));
      const bool isNamed = std::find(named.begin(), named.end(), a.wisp[i]) != named.end();
      if (!isNamed) {
        EXPECT_TRUE(same) << "master " << i << " is not in the edit";
      } else if (!same) {
        ++changed;
      }
    }
    EXPECT_EQ(changed, named.size());
    // The edited wisps' nodes (the others are as before the edit) stay outside the head.
    for (const StrandSet* set : {after->masters.get(), after->members.get()}) {
      for (std::size_t s = 0; s < set->strandCount(); ++s) {
        if (std::find(named.begin(), named.end(), set->wisp[s]) == named.end()) continue;
        for (std::size_t k = 1; k < set->size(s); ++k) {
          ASSERT_FALSE(after->head->inside(set->begin(s)[k])) << "strand " << s << " node " << k;
        }
      }
    }
  }
}

TEST(Edits, HangVeryWideCurlStrokeIsRefusedNotResampled) {
  // A curl stroke ten million pixels wide unprojects to kilometres, which resampled every
  // millimetre took minutes and gigabytes; it is refused in its report instead.
  const auto head = test::sphereHead();
  const HeadSamples samples(head, Grid::covering(head->scalpBounds(), 0.02, 0.1));
  EditContext context;
  context.samples = &samples;
  context.upTarget = Eigen::Vector3d(0.0, 0.25, 0.0);
  StrandSet masters;
  masters.add(straightDown(40), 0, true, StopReason::MaxNodes);
  Camera camera;
  camera.position = Eigen::Vector3d(0.1, 0.2, 0.6);
  camera.focalPoint = Eigen::Vector3d(0.1, 0.2, 0.0);
  WispEdit curl;
  curl.type = EditType::Curl;
  curl.wisps = {0};
  curl.stroke = Stroke{camera, {}};
  for (int i = 0; i < 20; ++i) curl.stroke.points.emplace_back(-5e6 + 5e5 * i, 300.0 + (i % 2 ? 50.0 : -50.0));
  const EditResult result = applyEdits(masters, {curl}, context);
  ASSERT_EQ(result.reports.size(), 1u);
  EXPECT_FALSE(result.reports[0].applied);
  EXPECT_EQ(result.reports[0].message.rfind("edits[0]: stroke: is ", 0), 0u) << result.reports[0].message;
  EXPECT_NE(result.reports[0].message.find("a curve may be at most 100 m"), std::string::npos) << result.reports[0].message;
  EXPECT_EQ(std::vector<Eigen::Vector3d>(result.masters.begin(0), result.masters.begin(0) + result.masters.size(0)),
            straightDown(40));
}

}  // namespace
}  // namespace hf

namespace hf {
namespace {

// === Drags of many wisps (issue 9, item 5) and edits that keep their hair (item 6)

/// Shortest segment whose direction counts for a turn, metres (a tenth of the default l): a
/// member pushed out of the head crumples into sub-millimetre zig-zags there, dragged or not.
constexpr double kVisibleSegment = 0.0005;

/// The longest segment and the sharpest turn (radians, between successive segments at least
/// kVisibleSegment long) of a strand.
struct Smoothness {
  double longest = 0.0;
  double sharpest = 0.0;
};

Smoothness smoothnessOf(const Eigen::Vector3d* p, std::size_t n) {
  Smoothness s;
  for (std::size_t k = 1; k < n; ++k) {
    s.longest = std::max(s.longest, (p[k] - p[k - 1]).norm());
    if (k + 1 < n) {
      const Eigen::Vector3d a = p[k] - p[k - 1], b = p[k + 1] - p[k];
      if (a.norm() > kVisibleSegment && b.norm() > kVisibleSegment) {
        s.sharpest = std::max(s.sharpest, std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)));
      }
    }
  }
  return s;
}

Smoothness smoothnessOf(const StrandSet& set, std::size_t s) { return smoothnessOf(set.begin(s), set.size(s)); }

std::vector<Eigen::Vector3d> pointsOf(const StrandSet& set, std::size_t s) {
  return {set.begin(s), set.begin(s) + set.size(s)};
}

/// The `count` wisps whose roots are nearest wisp `w`'s root, as a lasso around it selects.
std::vector<std::int32_t> wispsAround(const StrandSet& masters, std::size_t w, std::size_t count) {
  std::vector<std::pair<double, std::int32_t>> byDistance;
  for (std::size_t i = 0; i < masters.strandCount(); ++i) {
    byDistance.emplace_back((masters.begin(i)[0] - masters.begin(w)[0]).norm(), masters.wisp[i]);
  }
  std::sort(byDistance.begin(), byDistance.end());
  std::vector<std::int32_t> wisps;
  for (std::size_t i = 0; i < count && i < byDistance.size(); ++i) wisps.push_back(byDistance[i].second);
  std::sort(wisps.begin(), wisps.end());
  return wisps;
}

constexpr double kDegree = std::numbers::pi / 180.0;
/// A member may turn this much more sharply than the sharpest of its dragged master (the
/// preview) and its own undragged path. Measured: at most 62 degrees on the built-in head and 72
/// on Fig. 12's curls (65 before curves were lifted off the head, which brought the hair nearer
/// it), where members pushed out of the scalp bend more than their master; with frames from the
/// dragged master (before issue 9) members folded back, 112 to 125 degrees over.
constexpr double kMemberTurnTolerance = 75.0 * kDegree;
/// Longest member segment, in l: the master's 2 l plus what the push out adds (measured 2.35 l).
constexpr double kMemberSegmentSegments = 2.5;

/// Drags `count` wisps around the longest master at `fraction` of its length by `v`, and checks
/// the properties: the result's masters are the preview's, and no master or member of a
/// dragged wisp has a segment over 2 l or a turn sharper than the preview's (its master's) or
/// its undragged self's plus kMemberTurnTolerance.
void expectSmoothDrag(HairstyleDocument doc, std::size_t count, double fraction, const Eigen::Vector3d& v,
                      const std::filesystem::path& baseDir) {
  Pipeline pipeline;
  const auto base = pipeline.run(doc, baseDir);
  ASSERT_TRUE(base.has_value()) << base.error().message;
  const StrandSet& masters = *base->masters;
  std::size_t longest = 0;
  for (std::size_t w = 0; w < masters.strandCount(); ++w) {
    if (masters.size(w) > masters.size(longest)) longest = w;
  }
  const std::vector<std::int32_t> wisps = wispsAround(masters, longest, count);
  const auto node = static_cast<std::size_t>(std::lround(fraction * static_cast<double>(masters.size(longest) - 1)));
  const WispEdit drag = makeDragEdit(masters, wisps, masters.wisp[longest], node, v);
  ASSERT_EQ(drag.wisps, wisps);
  ASSERT_EQ(drag.roots.size(), wisps.size());
  const StrandSet preview = previewDrag(masters, drag, base->editContext());
  ASSERT_EQ(preview.strandCount(), wisps.size());

  doc.edits.push_back(drag);
  const auto r = pipeline.run(doc, baseDir);
  ASSERT_TRUE(r.has_value()) << r.error().message;
  ASSERT_TRUE(r->editReports->back().applied) << r->editReports->back().message;
  const double l = doc.growth.step;
  double sharpestMaster = 0.0, longestSegment = 0.0, worstExcess = -std::numbers::pi;
  for (std::size_t i = 0; i < preview.strandCount(); ++i) {
    const auto w = static_cast<std::size_t>(preview.wisp[i]);
    EXPECT_EQ(pointsOf(*r->masters, w), pointsOf(preview, i)) << "wisp " << w << ": the result is the preview";
    const Smoothness master = smoothnessOf(*r->masters, w);
    EXPECT_LE(master.longest, 2.0 * l) << "master of wisp " << w;
    sharpestMaster = std::max(sharpestMaster, master.sharpest);
    longestSegment = std::max(longestSegment, master.longest);
    // The grabbed node moved by v, up to the push out of the head and the resampling.
    const Eigen::Vector3d dropped = masters.begin(longest)[node] + v;
    if (masters.wisp[longest] == preview.wisp[i] && base->samples->distance(dropped) > 0.01) {
      double nearest = 1e9;
      for (std::size_t k = 0; k < r->masters->size(w); ++k) {
        nearest = std::min(nearest, (r->masters->begin(w)[k] - dropped).norm());
      }
      EXPECT_LT(nearest, 0.6 * l) << "the grabbed node is where it was dropped";
    }
  }
  // Members of the dragged wisps: as smooth as their master and their undragged selves.
  ASSERT_EQ(r->members->strandCount(), base->members->strandCount());
  std::size_t checked = 0;
  for (std::size_t s = 0; s < r->members->strandCount(); ++s) {
    const std::int32_t w = r->members->wisp[s];
    if (!std::binary_search(wisps.begin(), wisps.end(), w)) continue;
    ++checked;
    const Smoothness member = smoothnessOf(*r->members, s);
    const Smoothness master = smoothnessOf(*r->masters, static_cast<std::size_t>(w));
    const Smoothness undragged = smoothnessOf(*base->members, s);
    EXPECT_LE(member.longest, std::max(kMemberSegmentSegments * l, undragged.longest)) << "member " << s << " of wisp " << w;
    const double allowed = std::max(master.sharpest, undragged.sharpest) + kMemberTurnTolerance;
    EXPECT_LE(member.sharpest, allowed) << "member " << s << " of wisp " << w;
    longestSegment = std::max(longestSegment, member.longest);
    worstExcess = std::max(worstExcess, member.sharpest - std::max(master.sharpest, undragged.sharpest));
  }
  EXPECT_GT(checked, 0U);
  std::cout << "[ figures  ] " << wisps.size() << " wisps dragged " << v.norm() * 100 << " cm at " << fraction
            << ": longest segment " << longestSegment / l << " l, sharpest master turn " << sharpestMaster / kDegree
            << " deg, worst member turn over its bound " << worstExcess / kDegree << " deg\n";
}

TEST(Edits, DraggingFortyWispsAtOnceLeavesTheSmoothFanThePreviewShowed) {
  const auto head = test::mannequinHeadModel();
  const HairstyleDocument doc = test::documentWith(
      {test::fallingCurve(*head, 0), test::fallingCurve(*head, 90), test::fallingCurve(*head, -90)}, 100, 10);
  // Sideways and out, grabbed in the middle and near the tip; then a long pull near the root.
  expectSmoothDrag(doc, 40, 0.5, Eigen::Vector3d(0.06, 0.0, -0.03), ".");
  expectSmoothDrag(doc, 40, 0.9, Eigen::Vector3d(0.05, 0.03, -0.02), ".");
  expectSmoothDrag(doc, 40, 0.15, Eigen::Vector3d(0.0, 0.04, -0.08), ".");
}

TEST(Edits, DraggingFortyCurledWispsAtOnceStaysSmooth) {
  auto doc = readDocument(test::dataPath("styles/fig12_curly.json"));
  ASSERT_TRUE(doc.has_value()) << doc.error().message;
  doc->wisps.strands = 10;
  doc->edits.clear();
  expectSmoothDrag(*doc, 40, 0.5, Eigen::Vector3d(0.05, 0.0, -0.03), test::dataPath("styles"));
}

TEST(Edits, EveryMasterIsGrabbedAtTheSameFractionOfItsLength) {
  WispEdit drag;
  drag.type = EditType::Drag;
  drag.node = 49;
  EXPECT_EQ(dragNode(drag, 60), 49U);  // documents before the fraction: one index for all
  EXPECT_EQ(dragNode(drag, 30), 29U);
  drag.grab = 0.5;
  EXPECT_EQ(dragNode(drag, 61), 30U);
  EXPECT_EQ(dragNode(drag, 21), 10U);
  drag.grab = 1.0;
  EXPECT_EQ(dragNode(drag, 21), 20U);
  StrandSet masters;
  masters.add(straightDown(41), 0, true, StopReason::MaxNodes);
  masters.add(straightDown(11), 1, true, StopReason::MaxNodes);
  const WispEdit made = makeDragEdit(masters, {1}, 0, 30, Eigen::Vector3d(0.01, 0.0, 0.0));
  EXPECT_EQ(made.wisps, (std::vector<std::int32_t>{0, 1}));  // the grabbed wisp is added
  EXPECT_NEAR(made.grab, 0.75, kTol);
  EXPECT_EQ(dragNode(made, 11), 8U);  // round(0.75 * 10)
  ASSERT_EQ(made.roots.size(), 2U);
  EXPECT_EQ(made.roots[0], masters.begin(0)[0]);
  EXPECT_EQ(made.roots[1], masters.begin(1)[0]);
}

TEST(Edits, ALargeDragResamplesTheMasterToEquiLongSegments) {
  EditContext context;
  context.grow.step = 0.005;
  WispEdit drag;
  drag.type = EditType::Drag;
  drag.grab = 0.1;
  drag.translation = Eigen::Vector3d(0.0, 0.0, 0.1);  // 10 cm at node 4 of 40: 2.5 cm segments
  std::vector<double> source;
  const auto strand = straightDown(41);
  const auto moved = dragMaster(strand, drag, context, &source);
  ASSERT_EQ(source.size(), moved.size());
  EXPECT_GT(moved.size(), strand.size());
  EXPECT_LE(smoothnessOf(moved.data(), moved.size()).longest, context.grow.step + kTol);
  EXPECT_EQ(moved.front(), strand.front());
  EXPECT_NEAR((moved.back() - strand.back()).norm(), 0.0, kTol);  // the tip stays (§2.2.3)
  EXPECT_EQ(source.front(), 0.0);
  EXPECT_EQ(source.back(), 40.0);
  // A small drag is the paper's formula itself, node for node.
  drag.translation = Eigen::Vector3d(0.0, 0.0, 0.005);
  EXPECT_EQ(dragMaster(strand, drag, context), dragStrand(strand, 4, drag.translation));
}

}  // namespace
}  // namespace hf

namespace hf {
namespace {

/// Distance from `p` to the nearest of `points`.
double nearestOf(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& points) {
  double best = 1e30;
  for (const auto& q : points) best = std::min(best, (p - q).norm());
  return best;
}

/// Roots of the masters an edit changed.
std::vector<Eigen::Vector3d> editedRoots(const PipelineResult& r) {
  std::vector<Eigen::Vector3d> roots;
  for (std::size_t w = 0; w < r.edited->size(); ++w) {
    if ((*r.edited)[w]) roots.push_back(r.masters->begin(w)[0]);
  }
  return roots;
}

struct RootedEdit {
  std::shared_ptr<const HeadModel> head = test::mannequinHeadModel();
  HairstyleDocument doc = test::documentWith({test::fallingCurve(*head, 0), test::fallingCurve(*head, 90),
                                              test::fallingCurve(*head, -90)},
                                             100, 4);
  Pipeline pipeline;
  PipelineResult base = pipeline.run(doc, ".").value();
  WispEdit drag;  ///< ten wisps around the longest master, dragged 3 cm, with their roots

  RootedEdit() {
    std::size_t longest = 0;
    for (std::size_t w = 0; w < base.masters->strandCount(); ++w) {
      if (base.masters->size(w) > base.masters->size(longest)) longest = w;
    }
    drag = makeDragEdit(*base.masters, wispsAround(*base.masters, longest, 10), base.masters->wisp[longest],
                        base.masters->size(longest) / 2, Eigen::Vector3d(0.03, 0.0, -0.01));
  }

  /// The radius of an equal share of the scalp among `count` regions.
  double regionRadius(int count) const { return std::sqrt(head->scalpArea() / (std::numbers::pi * count)); }
};

TEST(Edits, AnEditWithRootsKeepsItsHairWhenTheWispCountChanges) {
  RootedEdit style;
  style.doc.edits = {style.drag};
  auto r = style.pipeline.run(style.doc, ".");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  ASSERT_TRUE(r->editReports->at(0).applied) << r->editReports->at(0).message;
  EXPECT_EQ(editedRoots(*r).size(), 10U);
  for (const auto& root : editedRoots(*r)) EXPECT_LT(nearestOf(root, style.drag.roots), 1e-12);

  // 100 -> 1000 wisps: the wisp at each stored root, so the same scalp area.
  style.doc.wisps.count = 1000;
  r = style.pipeline.run(style.doc, ".");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  ASSERT_TRUE(r->editReports->at(0).applied) << r->editReports->at(0).message;
  EXPECT_FALSE(r->editReports->at(0).stale);
  const auto hit = editedRoots(*r);
  EXPECT_EQ(hit.size(), 10U);
  for (const auto& root : hit) EXPECT_LT(nearestOf(root, style.drag.roots), kRootReach * style.regionRadius(1000));
  for (const auto& root : style.drag.roots) EXPECT_LT(nearestOf(root, hit), kRootReach * style.regionRadius(1000));

  // The same edit by index alone (a document before issue 9) hits other hair at 1000 wisps.
  WispEdit byIndex = style.drag;
  byIndex.roots.clear();
  style.doc.edits = {byIndex};
  r = style.pipeline.run(style.doc, ".");
  ASSERT_TRUE(r.has_value() && r->editReports->at(0).applied);
  std::size_t far = 0;
  for (const auto& root : editedRoots(*r)) far += nearestOf(root, style.drag.roots) > style.regionRadius(100) ? 1 : 0;
  EXPECT_GE(far, 5U) << "indices name other hair once the regions change";
}

TEST(Edits, RootsThatNameNoHairMakeTheEditStale) {
  RootedEdit style;
  WispEdit moved = style.drag;
  // The scalp moved away from the roots (another head): 5 cm outward from the scalp centroid.
  for (auto& root : moved.roots) root += 0.05 * (root - style.head->scalpCentroid()).normalized();
  style.doc.edits = {moved};
  const auto r = style.pipeline.run(style.doc, ".");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  const EditReport& report = r->editReports->at(0);
  EXPECT_FALSE(report.applied);
  EXPECT_TRUE(report.stale);
  EXPECT_EQ(report.message.rfind("edits[0]: stale: root 0 [", 0), 0U) << report.message;
  EXPECT_NE(report.message.find("off the scalp (another head?); not applied"), std::string::npos) << report.message;
  EXPECT_EQ(report.message.find('\n'), std::string::npos);
  // The run report says so too, not "applied".
  const auto json = nlohmann::json::parse(formatReport(*r, style.doc));
  ASSERT_EQ(json["edits"].size(), 1U);
  EXPECT_EQ(json["edits"][0]["status"], "stale");
  EXPECT_EQ(json["edits"][0]["type"], "drag");
  EXPECT_EQ(json["edits"][0]["message"], report.message);
  EXPECT_EQ(r->masters->points, style.base.masters->points);
  EXPECT_EQ(r->members->points, style.base.members->points);
  // Resolving it directly says the same.
  const ResolvedWisps resolved = resolveEditWisps(moved, *r->regions, *r->head);
  EXPECT_TRUE(resolved.wisps.empty());
  EXPECT_EQ(resolved.stale.rfind("root 0 [", 0), 0U) << resolved.stale;
}

TEST(Edits, AnOldDocumentsIndicesWorkAsBefore) {
  RootedEdit style;
  WispEdit byIndex = style.drag;
  byIndex.roots.clear();
  style.doc.edits = {byIndex};
  const auto old = style.pipeline.run(style.doc, ".");
  style.doc.edits = {style.drag};
  const auto rooted = style.pipeline.run(style.doc, ".");
  ASSERT_TRUE(old && rooted);
  EXPECT_TRUE(old->editReports->at(0).applied);
  EXPECT_EQ(old->allStrands().points, rooted->allStrands().points);  // same wisps, same result
  EXPECT_EQ(resolveEditWisps(byIndex, *old->regions, *old->head).wisps, byIndex.wisps);
}

TEST(Edits, WispCountOverridePinsTheRootsOfOldEdits) {
  RootedEdit style;
  WispEdit byIndex = style.drag;
  byIndex.roots.clear();
  style.doc.edits = {byIndex};
  const auto pinned = withWispCount(style.pipeline, style.doc, 1000, ".");
  ASSERT_TRUE(pinned.has_value()) << pinned.error().message;
  EXPECT_EQ(pinned->wisps.count, 1000);
  ASSERT_EQ(pinned->edits.size(), 1U);
  EXPECT_EQ(pinned->edits[0].roots, style.drag.roots);  // the roots of the wisps it named at 100
  const auto r = style.pipeline.run(*pinned, ".");
  ASSERT_TRUE(r.has_value() && r->editReports->at(0).applied);
  for (const auto& root : editedRoots(*r)) EXPECT_LT(nearestOf(root, style.drag.roots), kRootReach * style.regionRadius(1000));
}

}  // namespace
}  // namespace hf
