// SPDX-License-Identifier: GPL-3.0-or-later
// The pipeline's cache: a cached run equals a fresh pipeline's, byte for byte, after any change
// of the document; a failed or cancelled run leaves the cache as it was.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <type_traits>
#include <numbers>

#include "hf/constraints/curve_geometry.h"
#include "hf/exception.h"
#include "hf/pipeline.h"
#include "support/builders.h"
#include "support/temp_dir.h"

namespace hf {
namespace {

static_assert(!std::is_copy_constructible_v<Pipeline> && !std::is_copy_assignable_v<Pipeline>,
              "a copy of a pipeline would share its cache");
static_assert(std::is_nothrow_move_constructible_v<Pipeline> && std::is_nothrow_move_assignable_v<Pipeline>);

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}
template <class T>
bool sameBytes(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

void expectSameStrands(const StrandSet& a, const StrandSet& b, const char* what) {
  EXPECT_TRUE(sameBytes(a.points, b.points)) << what << ".points";
  EXPECT_TRUE(sameBytes(a.offsets, b.offsets)) << what << ".offsets";
  EXPECT_TRUE(sameBytes(a.wisp, b.wisp)) << what << ".wisp";
  EXPECT_TRUE(sameBytes(a.master, b.master)) << what << ".master";
  EXPECT_TRUE(sameBytes(a.stop, b.stop)) << what << ".stop";
}

void expectSameSamples(const HeadSamples& a, const HeadSamples& b) {
  ASSERT_TRUE(a.grid() == b.grid());
  for (std::int64_t i = 0; i < a.grid().nodeCount(); ++i) {
    ASSERT_TRUE(sameBytes(a.headDistance(i), b.headDistance(i)) && sameBytes(a.scalpDistance(i), b.scalpDistance(i)) &&
                sameBytes(a.scalpNormal(i), b.scalpNormal(i)) && sameBytes(a.scalpPoint(i), b.scalpPoint(i)))
        << "samples differ at node " << i;
  }
}

void expectSameCurves(const std::vector<CurveGeometry>& a, const std::vector<CurveGeometry>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].type, b[i].type);
    EXPECT_TRUE(sameBytes(a[i].points, b[i].points) && sameBytes(a[i].wavy, b[i].wavy) &&
                sameBytes(a[i].circle, b[i].circle) && sameBytes(a[i].tiePoint, b[i].tiePoint) &&
                sameBytes(a[i].curl.amplitude, b[i].curl.amplitude) &&
                sameBytes(a[i].curl.frequency, b[i].curl.frequency) &&
                sameBytes(a[i].curl.inflexions, b[i].curl.inflexions))
        << "curves[" << i << "]";
  }
}

void expectSameSummary(const CurlSummary& a, const CurlSummary& b) {
  EXPECT_TRUE(sameBytes(a.fittedAmplitude, b.fittedAmplitude) && sameBytes(a.fittedFrequency, b.fittedFrequency) &&
              a.wisps == b.wisps && a.measured == b.measured &&
              sameBytes(a.realisedAmplitude, b.realisedAmplitude) &&
              sameBytes(a.realisedFrequency, b.realisedFrequency));
}

/// Every array of every member of two results is the same, byte for byte.
void expectSameResult(const PipelineResult& a, const PipelineResult& b) {
  EXPECT_TRUE(sameBytes(a.head->mesh().vertices, b.head->mesh().vertices));
  EXPECT_TRUE(sameBytes(a.head->mesh().faces, b.head->mesh().faces));
  expectSameSamples(*a.samples, *b.samples);
  expectSameCurves(*a.curves, *b.curves);
  EXPECT_TRUE(sameBytes(a.constraints->nodes, b.constraints->nodes) &&
              sameBytes(a.constraints->vectors, b.constraints->vectors) &&
              sameBytes(a.constraints->curves, b.constraints->curves) &&
              sameBytes(a.constraints->reached, b.constraints->reached))
      << "constraints";
  EXPECT_TRUE(a.field->grid == b.field->grid && sameBytes(a.field->vectors, b.field->vectors) &&
              sameBytes(a.field->constrained, b.field->constrained) && sameBytes(a.field->hops, b.field->hops) &&
              sameBytes(a.field->curve, b.field->curve))
      << "field";
  const WispRegions &ra = *a.regions, &rb = *b.regions;
  EXPECT_TRUE(sameBytes(ra.centres, rb.centres) && sameBytes(ra.centreNormals, rb.centreNormals) &&
              sameBytes(ra.memberRoots, rb.memberRoots) && sameBytes(ra.memberOffsets, rb.memberOffsets) &&
              sameBytes(ra.samples, rb.samples) && sameBytes(ra.sampleRegion, rb.sampleRegion) &&
              sameBytes(ra.curveWisp, rb.curveWisp))
      << "regions";
  expectSameStrands(*a.grownMasters, *b.grownMasters, "grownMasters");
  expectSameStrands(*a.masters, *b.masters, "masters");
  expectSameStrands(*a.members, *b.members, "members");
  expectSameStrands(a.allStrands(), b.allStrands(), "allStrands()");
  ASSERT_EQ(a.editReports->size(), b.editReports->size());
  for (std::size_t e = 0; e < a.editReports->size(); ++e) {
    const EditReport &x = (*a.editReports)[e], &y = (*b.editReports)[e];
    EXPECT_EQ(x.applied, y.applied);
    EXPECT_EQ(x.message, y.message);
    EXPECT_EQ(x.stale, y.stale);
    ASSERT_EQ(x.curl.has_value(), y.curl.has_value());
    if (x.curl) expectSameSummary(*x.curl, *y.curl);
  }
  EXPECT_EQ(*a.edited, *b.edited);
  EXPECT_TRUE(sameBytes(*a.curlOwner, *b.curlOwner));
  ASSERT_EQ(a.curls->size(), b.curls->size());
  for (std::size_t k = 0; k < a.curls->size(); ++k) {
    EXPECT_EQ((*a.curls)[k].curve, (*b.curls)[k].curve);
    expectSameSummary((*a.curls)[k].summary, (*b.curls)[k].summary);
  }
  EXPECT_TRUE(sameBytes(a.grow.step, b.grow.step) && sameBytes(a.grow.stop, b.grow.stop) &&
              a.grow.maxNodes == b.grow.maxNodes && a.grow.sampling == b.grow.sampling);
}

/// `cached`'s outcome equals a fresh pipeline's on `doc`: both fail with the same message, or
/// both succeed with the same bytes.
/// A fresh pipeline reads its head samples from `samplesCache` when given (they are the bytes
/// the samples stage computed, checked on load), which keeps the randomised test fast.
void expectCachedEqualsFresh(const Expected<PipelineResult>& cached, const HairstyleDocument& doc,
                             const std::filesystem::path& samplesCache = {}) {
  Pipeline fresh(PipelineOptions{samplesCache});
  const auto expected = fresh.run(doc, ".");
  ASSERT_EQ(cached.has_value(), expected.has_value())
      << (cached ? expected.error().message : cached.error().message);
  if (!cached) {
    EXPECT_EQ(cached.error().message, expected.error().message);
    return;
  }
  expectSameResult(*cached, *expected);
}

bool recomputedAny(const PipelineResult& r) {
  for (const bool b : r.recomputed) {
    if (b) return true;
  }
  return false;
}

/// One edit of each type, on wisps by index.
std::vector<WispEdit> editPool(const HeadModel& head) {
  WispEdit cut;
  cut.type = EditType::Cut;
  cut.wisps = {0, 1, 2, 3, 4, 5};
  const Camera camera = test::sideCamera();
  const Eigen::Vector2d at = projectToPixel(camera, Eigen::Vector3d(0.0, 0.12, 0.0));
  cut.stroke = Stroke{camera, {at - Eigen::Vector2d(400, 0), at + Eigen::Vector2d(400, 0)}};
  WispEdit drag;
  drag.type = EditType::Drag;
  drag.wisps = {1, 2};
  drag.node = 6;
  drag.grab = 0.5;
  drag.translation = Eigen::Vector3d(0.02, -0.01, 0.01);
  WispEdit curl;
  curl.type = EditType::Curl;
  curl.wisps = {3};
  Camera near = test::sideCamera();
  near.position = head.scalpCentroid() + Eigen::Vector3d(0.6, -0.1, 0.0);
  near.focalPoint = head.scalpCentroid() + Eigen::Vector3d(0.0, -0.1, 0.0);
  curl.stroke.camera = near;
  for (int i = 0; i <= 60; ++i) curl.stroke.points.emplace_back(300 + 40 * std::sin(2 * std::numbers::pi * i / 20.0), 100 + 6.0 * i);
  WispEdit regenerate;
  regenerate.type = EditType::Regenerate;
  regenerate.wisps = {4, 5};
  regenerate.curves = {test::fallingCurve(head, 45, 20, 0.1)};
  return {cut, drag, curl, regenerate};
}

/// A small hairstyle on the built-in head: two straight curves and a curl curve, few wisps.
HairstyleDocument smallDocument(const HeadModel& head) {
  HairstyleDocument doc = test::documentWith(
      {test::fallingCurve(head, 0), test::fallingCurve(head, 90),
       test::wavyCurve(test::fallingCurve(head, -60, 30, 0.16), 0.006, 0.036)},
      10, 4);
  doc.grid.cell = 0.012;
  doc.grid.padding = 0.1;
  doc.growth.maxNodes = 80;
  return doc;
}

/// Kinds of change: one per parameter, then curves added or removed, then field.method, then
/// an edit toggled.
constexpr int kChangeKinds = 19;

/// Changes `doc` by one change of `kind`, to a value it does not have, picked with `rng`.
void changeOne(HairstyleDocument& doc, int kind, std::mt19937& rng, const std::vector<HairCurve>& curvePool) {
  auto other = [&](double current, std::initializer_list<double> values) {
    std::vector<double> others;
    for (const double v : values) {
      if (v != current) others.push_back(v);
    }
    return others[std::uniform_int_distribution<std::size_t>(0, others.size() - 1)(rng)];
  };
  auto otherInt = [&](int current, std::initializer_list<double> values) {
    return static_cast<int>(other(static_cast<double>(current), values));
  };
  switch (kind) {
    case 0: doc.grid.cell = other(doc.grid.cell, {0.010, 0.012, 0.014}); break;
    case 1: doc.grid.padding = other(doc.grid.padding, {0.08, 0.1, 0.12}); break;
    case 2: doc.field.sigma = other(doc.field.sigma, {0.95, 0.97, 0.985, 1.0}); break;
    case 3:
      doc.field.sampling = doc.field.sampling == Sampling::Trilinear ? Sampling::InverseDistance : Sampling::Trilinear;
      break;
    case 4: doc.field.tieOffset = other(doc.field.tieOffset, {0.02, 0.03, 0.04}); break;
    case 5: doc.growth.step = other(doc.growth.step, {0.004, 0.005, 0.006}); break;
    case 6: doc.growth.stop = other(doc.growth.stop, {0.03, 0.05, 0.08}); break;
    case 7: doc.growth.maxNodes = otherInt(doc.growth.maxNodes, {50, 80, 100}); break;
    case 8: doc.wisps.count = otherInt(doc.wisps.count, {8, 10, 12}); break;
    case 9: doc.wisps.strands = otherInt(doc.wisps.strands, {3, 4, 6}); break;
    case 10: doc.wisps.density = other(doc.wisps.density, {0.5, 0.75, 1.0}); break;
    case 11: doc.wisps.lengthSpread = otherInt(doc.wisps.lengthSpread, {0, 5, 10}); break;
    case 12:
      doc.wisps.deviation = doc.wisps.deviation.size() == 2 ? std::vector<Eigen::Vector2d>{{0.0, 0.5}, {0.5, 1.0}, {1.0, 1.5}}
                                                            : std::vector<Eigen::Vector2d>{{0.0, 1.0}, {1.0, 2.0}};
      break;
    case 13: doc.wisps.twist = other(doc.wisps.twist, {0.0, 90.0, 360.0}); break;
    case 14: doc.seed = static_cast<std::uint64_t>(other(static_cast<double>(doc.seed), {1, 2, 3})); break;
    case 15: doc.head.scale = other(doc.head.scale, {1.0, 1.04}); break;
    case 16: {  // a curve added from the pool, or one removed
      const bool add = doc.curves.size() < 2 || (doc.curves.size() < 5 && rng() % 2 == 0);
      if (add) {
        doc.curves.push_back(curvePool[rng() % curvePool.size()]);
      } else {
        doc.curves.erase(doc.curves.begin() + static_cast<std::ptrdiff_t>(rng() % doc.curves.size()));
      }
      break;
    }
    case 17:
      doc.field.method = doc.field.method == FieldMethod::Laplace ? FieldMethod::Propagation : FieldMethod::Laplace;
      break;
    default: {  // an edit toggled
      WispEdit& edit = doc.edits[rng() % doc.edits.size()];
      edit.enabled = !edit.enabled;
      break;
    }
  }
}

TEST(PipelineCache, RandomChangesCachedRunEqualsAFreshPipelineByteForByte) {
  // Every kind of change twice, in a seeded random order (each round shuffled).
  constexpr std::uint32_t kSeed = 20261217;
  constexpr int kRounds = 2;
  std::mt19937 rng(kSeed);
  const auto head = test::mannequinHeadModel();
  HairstyleDocument doc = smallDocument(*head);
  doc.edits = editPool(*head);
  for (auto& edit : doc.edits) edit.enabled = rng() % 2 == 0;
  const std::vector<HairCurve> curvePool = {
      test::fallingCurve(*head, 0), test::fallingCurve(*head, 90), test::fallingCurve(*head, -90),
      test::fallingCurve(*head, 180, 45, 0.08), test::backPonytail(*head),
      test::wavyCurve(test::fallingCurve(*head, -60, 30, 0.16), 0.006, 0.036)};
  std::vector<int> kinds;
  for (int round = 0; round < kRounds; ++round) {
    std::vector<int> order(kChangeKinds);
    for (int k = 0; k < kChangeKinds; ++k) order[static_cast<std::size_t>(k)] = k;
    std::shuffle(order.begin(), order.end(), rng);
    kinds.insert(kinds.end(), order.begin(), order.end());
  }
  const test::TempDir samplesCache;
  Pipeline cached;
  std::size_t ran = 0;
  for (std::size_t step = 0; step <= kinds.size(); ++step) {
    const int kind = step == 0 ? -1 : kinds[step - 1];
    SCOPED_TRACE("seed " + std::to_string(kSeed) + ", step " + std::to_string(step) + ", change kind " +
                 std::to_string(kind));
    if (step > 0) changeOne(doc, kind, rng, curvePool);
    const auto r = cached.run(doc, ".");
    expectCachedEqualsFresh(r, doc, samplesCache.path());
    if (HasFatalFailure()) return;
    ran += r.has_value() ? 1 : 0;
  }
  EXPECT_GT(ran, kinds.size() * 3 / 4) << "seed " << kSeed << ": most steps should make hair";
}

/// A sink that cancels the run at its `calls`-th progress report.
class CancelAt : public ProgressSink {
 public:
  explicit CancelAt(int calls) : calls_(calls) {}
  void progress(double /*fraction*/) override {
    if (--calls_ == 0) cancel();
  }

 private:
  int calls_;
};

TEST(PipelineCache, ACancelledRunLeavesTheCacheAsBefore) {
  const auto head = test::mannequinHeadModel();
  const HairstyleDocument doc = smallDocument(*head);
  Pipeline pipeline;
  ASSERT_TRUE(pipeline.run(doc, ".").has_value());
  HairstyleDocument changed = doc;
  changed.field.sigma = 0.97;  // field and everything after it
  changed.wisps.twist = 90.0;
  CancelAt sink(3);            // during the field
  EXPECT_THROW((void)pipeline.run(changed, ".", &sink), Cancelled);
  const auto again = pipeline.run(doc, ".");
  ASSERT_TRUE(again.has_value()) << again.error().message;
  EXPECT_FALSE(recomputedAny(*again)) << "the cancelled run changed the cache";
  expectCachedEqualsFresh(again, doc);
  expectCachedEqualsFresh(pipeline.run(changed, "."), changed);
}

TEST(PipelineCache, AFailedRunLeavesTheCacheAsBefore) {
  const auto head = test::mannequinHeadModel();
  const HairstyleDocument doc = smallDocument(*head);
  Pipeline pipeline;
  ASSERT_TRUE(pipeline.run(doc, ".").has_value());
  // A bad parameter, refused before any stage.
  HairstyleDocument bad = doc;
  bad.growth.step = -1.0;
  EXPECT_FALSE(pipeline.run(bad, ".").has_value());
  // A curve that misses the head, with a new head scale: the head is reloaded, then the curves fail.
  HairstyleDocument missing = doc;
  missing.head.scale = 1.04;
  HairCurve away;
  away.stroke = Stroke{test::sideCamera(), {{5.0, 5.0}, {40.0, 40.0}}};  // the top-left corner: no scalp there
  missing.curves.push_back(away);
  const auto failed = pipeline.run(missing, ".");
  ASSERT_FALSE(failed.has_value());
  EXPECT_EQ(failed.error().message.rfind("curves[3]", 0), 0u) << failed.error().message;
  const auto again = pipeline.run(doc, ".");
  ASSERT_TRUE(again.has_value()) << again.error().message;
  EXPECT_FALSE(recomputedAny(*again)) << "the failed run changed the cache";
  expectCachedEqualsFresh(again, doc);
}

TEST(PipelineCache, ACancelledRegenerateThrowsAndLeavesTheCacheAsBefore) {
  const auto head = test::mannequinHeadModel();
  HairstyleDocument doc = smallDocument(*head);
  Pipeline pipeline;
  ASSERT_TRUE(pipeline.run(doc, ".").has_value());
  HairstyleDocument regenerated = doc;
  regenerated.edits = {editPool(*head).back()};
  ASSERT_EQ(regenerated.edits[0].type, EditType::Regenerate);
  CancelAt sink(2);  // only the edits stage runs: its field solve reports first
  EXPECT_THROW((void)pipeline.run(regenerated, ".", &sink), Cancelled);
  const auto again = pipeline.run(doc, ".");
  ASSERT_TRUE(again.has_value());
  EXPECT_FALSE(recomputedAny(*again));
  const auto r = pipeline.run(regenerated, ".");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  for (int s = 0; s < kStageCount; ++s) {
    EXPECT_EQ(r->recomputed[static_cast<std::size_t>(s)], s == static_cast<int>(Stage::Edits)) << stageName(Stage(s));
  }
  ASSERT_TRUE(r->editReports->at(0).applied) << r->editReports->at(0).message;
  expectCachedEqualsFresh(r, regenerated);
}

TEST(PipelineCache, AMovedPipelineKeepsItsCache) {
  const auto head = test::mannequinHeadModel();
  const HairstyleDocument doc = smallDocument(*head);
  Pipeline first;
  ASSERT_TRUE(first.run(doc, ".").has_value());
  Pipeline second = std::move(first);
  const auto r = second.run(doc, ".");
  ASSERT_TRUE(r.has_value());
  EXPECT_FALSE(recomputedAny(*r));
  Pipeline third;
  third = std::move(second);
  EXPECT_FALSE(recomputedAny(*third.run(doc, ".")));
}

TEST(PipelineCache, TheCurlStageIsItsOwnStage) {
  EXPECT_STREQ(stageName(Stage::Curl), "curl");
  const auto head = test::mannequinHeadModel();
  const HairstyleDocument doc = smallDocument(*head);
  Pipeline pipeline;
  const auto r = pipeline.run(doc, ".");
  ASSERT_TRUE(r.has_value());
  EXPECT_TRUE(r->recomputed[static_cast<std::size_t>(Stage::Curl)]);
  HairstyleDocument twisted = doc;
  twisted.wisps.twist = 45.0;
  const auto t = pipeline.run(twisted, ".");
  ASSERT_TRUE(t.has_value());
  EXPECT_FALSE(t->recomputed[static_cast<std::size_t>(Stage::Curl)]);
  EXPECT_TRUE(t->recomputed[static_cast<std::size_t>(Stage::Members)]);
}

}  // namespace
}  // namespace hf
