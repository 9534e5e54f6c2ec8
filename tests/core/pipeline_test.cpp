// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/pipeline.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <map>
#include <numbers>

#include "hf/constraints/curve_geometry.h"
#include "hf/geometry/mannequin.h"
#include "hf/io/document_io.h"
#include "hf/io/head_io.h"
#include "hf/io/mesh_io.h"
#include "hf/io/report.h"
#include "hf/strands/curl.h"
#include "support/builders.h"
#include "support/temp_dir.h"

namespace hf {
namespace {

constexpr double kOnScalp = 1e-6;
constexpr double kSegmentTol = 1e-9;

/// Every `stride`-th strand's nodes are outside the head (checked with the exact tree).
void expectOutside(const PipelineResult& r, const StrandSet& strands, std::size_t stride) {
  std::size_t inside = 0;
  for (std::size_t s = 0; s < strands.strandCount(); s += stride) {
    for (std::size_t k = 1; k < strands.size(s); ++k) inside += r.head->inside(strands.begin(s)[k]) ? 1 : 0;
  }
  EXPECT_EQ(inside, 0u);
}

HairstyleDocument fourCurves(int wisps = 30, int strands = 20) {
  const auto head = test::mannequinHeadModel();
  return test::documentWith({test::fallingCurve(*head, 0), test::fallingCurve(*head, 90),
                             test::fallingCurve(*head, -90), test::fallingCurve(*head, 180, 45, 0.08)},
                            wisps, strands);
}

TEST(Pipeline, DefaultHeadStraightCurvesGrowValidHair) {
  Pipeline pipeline;
  const HairstyleDocument doc = fourCurves();
  auto result = pipeline.run(doc, ".");
  ASSERT_TRUE(result.has_value()) << result.error().message;
  const PipelineResult& r = *result;
  ASSERT_EQ(r.masters->strandCount(), 30u);
  EXPECT_EQ(r.members->strandCount(), 30u * 19u);
  std::size_t grown = 0;
  for (std::size_t w = 0; w < 30; ++w) {
    const Eigen::Vector3d* p = r.masters->begin(w);
    EXPECT_LT(r.head->closestScalpPoint(p[0]).distance, kOnScalp);
    for (std::size_t k = 1; k < r.masters->size(w); ++k) {
      EXPECT_NEAR((p[k] - p[k - 1]).norm(), doc.growth.step, kSegmentTol);
    }
    grown += r.masters->size(w) > 5 ? 1 : 0;
  }
  EXPECT_GT(grown, 20u) << "most wisps should grow hair";
  for (std::size_t s = 0; s < r.members->strandCount(); ++s) {
    const auto w = static_cast<std::size_t>(r.members->wisp[s]);
    const auto n = r.masters->size(w);
    EXPECT_LE(r.members->size(s), n);
    EXPECT_GE(r.members->size(s) + static_cast<std::size_t>(doc.wisps.lengthSpread), n);
    EXPECT_LT(r.head->closestScalpPoint(r.members->begin(s)[0]).distance, kOnScalp);
  }
  expectOutside(r, *r.masters, 1);
  expectOutside(r, *r.members, 3);
}

TEST(Pipeline, LaplaceMethodGrowsFromTheHarmonicFieldOfThePropagatedOne) {
  HairstyleDocument doc = fourCurves(20, 4);
  doc.field.method = FieldMethod::Laplace;
  Pipeline pipeline;
  auto result = pipeline.run(doc, ".");
  ASSERT_TRUE(result.has_value()) << result.error().message;
  const PipelineResult& r = *result;
  ASSERT_TRUE(r.laplace.has_value());
  ASSERT_TRUE(r.propagatedField && r.field);
  EXPECT_NE(r.propagatedField.get(), r.field.get());
  // The propagated field is equation (1)'s; the field is its Laplace solve, node for node.
  const VectorField propagated = solveField(*r.constraints, *r.samples, FieldOptions{doc.field.sigma});
  EXPECT_EQ(r.propagatedField->vectors, propagated.vectors);
  const LaplaceField expected = solveLaplaceField(propagated);
  EXPECT_EQ(r.field->vectors, expected.field.vectors);
  EXPECT_EQ(r.field->hops, propagated.hops);
  EXPECT_EQ(r.laplace->iterations, expected.stats.iterations);
  EXPECT_EQ(r.laplace->unknowns, expected.stats.unknowns);
  EXPECT_TRUE(r.laplace->converged);
  // The multigrid-preconditioned solve of the three components needs 8 iterations here (24
  // when coarse levels fixed every node beside a curve and prolongation lost weight at the head).
  EXPECT_LE(r.laplace->iterations, 10);
  EXPECT_LT(harmonicResidual(*r.field), 1e-4);
  // Hair grows from it: roots on the scalp, every node finite and outside the head, and growth
  // ends (a harmonic field does not decay, so mostly by the node limit or the grid's edge).
  ASSERT_EQ(r.masters->strandCount(), 20u);
  for (const StrandSet* set : {r.masters.get(), r.members.get()}) {
    for (std::size_t s = 0; s < set->strandCount(); ++s) {
      EXPECT_LT(r.head->closestScalpPoint(set->begin(s)[0]).distance, kOnScalp);
      EXPECT_LE(set->size(s), static_cast<std::size_t>(doc.growth.maxNodes));
      for (std::size_t k = 0; k < set->size(s); ++k) EXPECT_TRUE(set->begin(s)[k].allFinite());
    }
  }
  expectOutside(r, *r.masters, 1);
  // Under propagation the two fields are one, and no solve is reported.
  doc.field.method = FieldMethod::Propagation;
  auto paper = pipeline.run(doc, ".");
  ASSERT_TRUE(paper.has_value()) << paper.error().message;
  EXPECT_FALSE(paper->laplace.has_value());
  EXPECT_EQ(paper->propagatedField.get(), paper->field.get());
  EXPECT_EQ(paper->field->vectors, propagated.vectors);
}

TEST(Pipeline, SameSeedSameStrandsAndCacheSkipsCleanStages) {
  Pipeline a, b;
  HairstyleDocument doc = fourCurves();
  const auto first = a.run(doc, ".");
  const auto second = b.run(doc, ".");
  ASSERT_TRUE(first && second);
  EXPECT_EQ(first->allStrands().points, second->allStrands().points);
  const auto again = a.run(doc, ".");
  for (int s = 0; s < kStageCount; ++s) EXPECT_FALSE(again->recomputed[static_cast<std::size_t>(s)]);
  EXPECT_EQ(again->members, first->members);
  doc.seed = 99;
  const auto reseeded = a.run(doc, ".");
  EXPECT_FALSE(reseeded->recomputed[static_cast<std::size_t>(Stage::Field)]);
  EXPECT_TRUE(reseeded->recomputed[static_cast<std::size_t>(Stage::Regions)]);
  EXPECT_NE(reseeded->allStrands().points, first->allStrands().points);
  doc.wisps.twist = 30.0;
  const auto twisted = a.run(doc, ".");
  EXPECT_FALSE(twisted->recomputed[static_cast<std::size_t>(Stage::Masters)]);
  EXPECT_TRUE(twisted->recomputed[static_cast<std::size_t>(Stage::Members)]);
}

TEST(Pipeline, AdoptedHeadIsNotReadAgain) {
  const HairstyleDocument doc = fourCurves(8, 4);
  const auto head = loadHead(doc.head, ".");
  ASSERT_TRUE(head);
  Pipeline pipeline;
  pipeline.adoptHead(doc.head, ".", *head);
  const auto run = pipeline.run(doc, ".");
  ASSERT_TRUE(run);
  EXPECT_FALSE(run->recomputed[static_cast<std::size_t>(Stage::Head)]);
  EXPECT_EQ(run->head, *head);
  EXPECT_TRUE(run->recomputed[static_cast<std::size_t>(Stage::Curves)]);
  // The built-in head reads no file: another base folder is the same head.
  EXPECT_FALSE(pipeline.run(doc, "..")->recomputed[static_cast<std::size_t>(Stage::Head)]);
}

// The A/B view runs the document again with the other field method on a second pipeline: given
// A's head and samples it samples nothing again, and grows what a fresh pipeline grows.
TEST(Pipeline, AdoptedSamplesAreNotBuiltAgain) {
  HairstyleDocument doc = fourCurves(8, 4);
  Pipeline a;
  const auto first = a.run(doc, ".");
  ASSERT_TRUE(first) << first.error().message;
  doc.field.method = FieldMethod::Laplace;
  // A new pipeline given A's head and samples, run on `d`.
  const auto runAdopting = [&](const HairstyleDocument& d) {
    Pipeline b;
    b.adoptHead(d.head, ".", first->head);
    b.adoptSamples(first->samples);
    return b.run(d, ".");
  };
  const auto second = runAdopting(doc);
  ASSERT_TRUE(second) << second.error().message;
  EXPECT_FALSE(second->recomputed[static_cast<std::size_t>(Stage::Head)]);
  EXPECT_FALSE(second->recomputed[static_cast<std::size_t>(Stage::Samples)]);
  EXPECT_EQ(second->samples, first->samples);
  Pipeline fresh;
  const auto expected = fresh.run(doc, ".");
  ASSERT_TRUE(expected);
  EXPECT_EQ(second->field->vectors, expected->field->vectors);
  EXPECT_EQ(second->allStrands().points, expected->allStrands().points);
  // Samples of another grid are not used.
  doc.grid.cell *= 1.5;
  const auto coarser = runAdopting(doc);
  ASSERT_TRUE(coarser) << coarser.error().message;
  EXPECT_TRUE(coarser->recomputed[static_cast<std::size_t>(Stage::Samples)]);
  EXPECT_NE(coarser->samples, first->samples);
}

TEST(Pipeline, AdoptedHeadWithARelativeMeshIsKeyedByItsFolder) {
  const test::TempDir dir;
  ASSERT_TRUE(writeObjMesh(mannequinHead(), dir.path() / "head.obj"));
  HairstyleDocument doc = fourCurves(8, 4);
  doc.head.mesh = "head.obj";
  const auto head = loadHead(doc.head, dir.path());
  ASSERT_TRUE(head);
  Pipeline pipeline;
  pipeline.adoptHead(doc.head, dir.path() / "elsewhere", *head);  // another folder: not used
  const auto run = pipeline.run(doc, dir.path());
  ASSERT_TRUE(run) << run.error().message;
  EXPECT_TRUE(run->recomputed[static_cast<std::size_t>(Stage::Head)]);
  EXPECT_NE(run->head, *head);
  pipeline.adoptHead(doc.head, dir.path(), *head);  // the cached head has this key: kept
  EXPECT_EQ(pipeline.run(doc, dir.path())->head, run->head);
}

TEST(Pipeline, PonytailConvergesOnTheTiePoint) {
  const auto head = test::mannequinHeadModel();
  const HairCurve pony = test::backPonytail(*head);
  Pipeline pipeline;
  const auto result = pipeline.run(test::documentWith({pony}, 40, 10), ".");
  ASSERT_TRUE(result.has_value()) << result.error().message;
  const Eigen::Vector3d O = result->curves->front().tiePoint;
  std::size_t converging = 0;
  for (std::size_t w = 0; w < result->masters->strandCount(); ++w) {
    double nearest = 1e9;
    for (std::size_t k = 0; k < result->masters->size(w); ++k) {
      nearest = std::min(nearest, (result->masters->begin(w)[k] - O).norm());
    }
    converging += nearest < 0.03 ? 1 : 0;
  }
  EXPECT_GT(converging, result->masters->strandCount() * 3 / 4);
  expectOutside(*result, *result->masters, 1);
}

TEST(Pipeline, BadInputsNameTheirKey) {
  Pipeline pipeline;
  HairstyleDocument doc = fourCurves();
  doc.grid.cell = -1.0;
  auto r = pipeline.run(doc, ".");
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("grid.cell"), std::string::npos);

  doc = fourCurves();
  HairCurve missing;
  missing.stroke = Stroke{Camera{}, {{1, 1}, {20, 20}}};
  doc.curves.push_back(missing);
  r = pipeline.run(doc, ".");
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("curves[4].stroke"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("misses the head"), std::string::npos);

  doc = fourCurves();
  doc.head.mesh = "no/such/head.obj";
  r = pipeline.run(doc, ".");
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("head.obj"), std::string::npos) << r.error().message;
}

TEST(Pipeline, RealHeadsGrowHairOutsideTheHead) {
  HF_REQUIRE_SHARED_HEADS();
  for (const char* name : {"lps_head.obj", "ponytail_head.obj"}) {
    SCOPED_TRACE(name);
    const auto head = test::sharedHeadModel(name);
    HairstyleDocument doc = test::documentWith({test::fallingCurve(*head, 0), test::fallingCurve(*head, 90),
                                                test::fallingCurve(*head, -90)},
                                               30, 10);
    doc.head.mesh = test::sharedHead(name).string();
    Pipeline pipeline;
    const auto r = pipeline.run(doc, ".");
    ASSERT_TRUE(r.has_value()) << r.error().message;
    std::size_t grown = 0;
    for (std::size_t w = 0; w < r->masters->strandCount(); ++w) grown += r->masters->size(w) > 5 ? 1 : 0;
    EXPECT_GT(grown, 15u);
    expectOutside(*r, *r->masters, 1);
    expectOutside(*r, *r->members, 2);
  }
}

}  // namespace
}  // namespace hf

namespace hf {
namespace {

TEST(Pipeline, CurlCurveCurlsItsWispsWithTheStrokesPeriodAndAmplitude) {
  // A wavy curl curve falling from the back of the head: amplitude 6 mm, period 36 mm.
  constexpr double A = 0.006, period = 0.036;
  const auto head = test::mannequinHeadModel();
  const HairCurve base = test::fallingCurve(*head, 0, 30, 0.16);
  const HairCurve wavy = test::wavyCurve(base, A, period);
  Pipeline curled;
  const auto r = curled.run(test::documentWith({wavy}, 30, 5), ".");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  const CurlFit& fit = r->curves->front().curl;
  EXPECT_NEAR(fit.amplitude, A, 0.15 * A);
  EXPECT_NEAR(1.0 / fit.frequency, period, 0.1 * period);
  std::size_t governed = 0;
  for (std::size_t w = 0; w < r->masters->strandCount(); ++w) {
    const std::vector<Eigen::Vector3d> grown(r->grownMasters->begin(w), r->grownMasters->begin(w) + r->grownMasters->size(w));
    if ((*r->curlOwner)[w] != 0) {
      // Hair that does not flow along the curl is not curled (curl_owner.h; issue 9).
      ASSERT_EQ(r->masters->size(w), grown.size());
      for (std::size_t k = 0; k < grown.size(); ++k) EXPECT_EQ(r->masters->begin(w)[k], grown[k]);
      continue;
    }
    ++governed;
    // Resampled to 8 segments a period (1/P = 36 mm > 8 x 5 mm: already fine here), then curled.
    const auto path = resampleForCurl(grown, fit.frequency);
    const auto expected = curlStrand(path, CurlParams{fit.amplitude, fit.frequency}, r->head->scalpCentroid());
    ASSERT_EQ(r->masters->size(w), path.size());
    EXPECT_EQ(r->masters->begin(w)[0], grown[0]);  // roots never move
    double maxOffset = 0.0;
    for (std::size_t k = 0; k < path.size(); ++k) {
      // Equation (4) exactly, except where a node had to be pushed out of the head.
      EXPECT_LT((r->masters->begin(w)[k] - expected[k]).norm(), 2e-3);
      maxOffset = std::max(maxOffset, (r->masters->begin(w)[k] - path[k]).norm());
    }
    if (static_cast<double>(grown.size()) * 0.005 > period) {
      // x and y offsets of radius A around an axis moved by A: the farthest point is 2A away.
      EXPECT_NEAR(maxOffset, 2.0 * fit.amplitude, 0.15 * fit.amplitude);
    }
  }
  // The hair along the curl (at least one master) and not the rest.
  EXPECT_GE(governed, 1u);
  EXPECT_LT(governed, r->masters->strandCount() / 2);
  expectOutside(*r, *r->masters, 1);
}

TEST(Pipeline, AbsurdGridIsRefusedWithAMessage) {
  Pipeline pipeline;
  HairstyleDocument doc = fourCurves();
  doc.grid.cell = 0.0001;
  const auto r = pipeline.run(doc, ".");
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("grid"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("larger cell"), std::string::npos) << r.error().message;
}

// === Issue 8, section 6

TEST(Pipeline, SilentCurveBeyondTheGridIsAnErrorNamingIt) {
  // A straight curve 2 m above the head constrained nothing and was silently ignored.
  Pipeline pipeline;
  HairstyleDocument doc = fourCurves(10, 2);
  HairCurve above;
  above.points = {{0.0, 2.0, 0.0}, {0.0, 2.3, 0.1}};
  doc.curves.insert(doc.curves.begin() + 3, above);
  const auto r = pipeline.run(doc, ".");
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().message.rfind("curves[3]: sets no constraint: no point of it lies in the field grid [", 0), 0u)
      << r.error().message;
  EXPECT_EQ(r.error().message.find('\n'), std::string::npos);
}

TEST(Pipeline, SilentRegenerateCurveBeyondTheGridIsRefusedInItsReport) {
  Pipeline pipeline;
  HairstyleDocument doc = fourCurves(10, 2);
  WispEdit regenerate;
  regenerate.type = EditType::Regenerate;
  regenerate.wisps = {1};
  HairCurve above;
  above.points = {{0.0, 2.0, 0.0}, {0.0, 2.3, 0.1}};
  regenerate.curves = {above};
  doc.edits = {regenerate};
  const auto r = pipeline.run(doc, ".");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  ASSERT_EQ(r->editReports->size(), 1u);
  EXPECT_FALSE(r->editReports->at(0).applied);
  EXPECT_EQ(r->editReports->at(0).message.rfind("edits[0]: curves[0]: sets no constraint", 0), 0u)
      << r->editReports->at(0).message;
}

TEST(Pipeline, MessagePaddingTooLargeBlamesGridPadding) {
  Pipeline pipeline;
  HairstyleDocument doc = fourCurves(10, 2);
  doc.grid.padding = 100.0;
  const auto r = pipeline.run(doc, ".");
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().message.rfind("grid.padding: a grid of ", 0), 0u) << r.error().message;
  EXPECT_NE(r.error().message.find("use a smaller padding"), std::string::npos) << r.error().message;
}

TEST(Pipeline, MessageNodeLimitPrintsTheCellAndTheCountsNotZero) {
  // "grid too large: cell 0.000000 m" printed a cell of 1e-7 m as 0.
  Pipeline pipeline;
  HairstyleDocument doc = fourCurves(10, 2);
  doc.grid.cell = 1e-7;
  const auto r = pipeline.run(doc, ".");
  ASSERT_FALSE(r.has_value());
  const std::string& m = r.error().message;
  EXPECT_EQ(m.rfind("grid.cell: a grid of ", 0), 0u) << m;
  EXPECT_NE(m.find("at a cell of 1e-07 m"), std::string::npos) << m;
  EXPECT_NE(m.find("exceeds the limit of 8388608 nodes"), std::string::npos) << m;
  EXPECT_EQ(m.find("0.000000"), std::string::npos) << m;
}

TEST(Pipeline, NonFiniteValidateRefusesExtremeValuesOfADocumentBuiltInCode) {
  // The GUI builds documents without the reader: validate holds the same limits.
  auto refused = [](const HairstyleDocument& doc, const std::string& key) {
    const auto ok = Pipeline::validate(doc);
    ASSERT_FALSE(ok.has_value()) << key;
    EXPECT_EQ(ok.error().message.rfind(key + ": ", 0), 0u) << ok.error().message;
  };
  HairstyleDocument doc = fourCurves(10, 2);
  ASSERT_TRUE(Pipeline::validate(doc).has_value());
  {
    HairstyleDocument d = doc;
    d.wisps.twist = 1e308;
    refused(d, "wisps.twist");
  }
  {
    HairstyleDocument d = doc;
    d.growth.step = 1e-300;
    refused(d, "growth.step");
  }
  {
    HairstyleDocument d = doc;
    d.growth.stop = 2.0;
    refused(d, "growth.stop");
  }
  {
    HairstyleDocument d = doc;
    d.field.tieOffset = 1e6;
    refused(d, "field.tie_offset");
  }
  {
    HairstyleDocument d = doc;
    d.wisps.deviation = {{0.0, 1.0}, {1.0, 1e300}};
    refused(d, "wisps.deviation[1]");
  }
  {
    HairstyleDocument d = doc;
    d.curves[2].points[1].x() = 1e300;
    refused(d, "curves[2].points[1]");
  }
  {
    HairstyleDocument d = doc;
    WispEdit drag;
    drag.type = EditType::Drag;
    drag.wisps = {0};
    drag.translation = Eigen::Vector3d(1e50, 0.0, 0.0);
    d.edits = {drag};
    refused(d, "edits[0].translation");
  }
}

TEST(Pipeline, NonFiniteTinyGrowthStepWithCurlsIsRefusedAndTheSmallestAllowedIsFinite) {
  Pipeline pipeline;
  const auto head = test::mannequinHeadModel();
  HairstyleDocument doc = fourCurves(10, 2);
  doc.growth.step = 1e-12;
  EXPECT_FALSE(pipeline.run(doc, ".").has_value());
  // At the smallest step allowed the masters curl and every node is finite.
  doc.growth.step = kMinGrowthStep;
  doc.growth.maxNodes = 60;
  HairCurve curl;
  curl.type = CurveType::Curl;
  for (int i = 0; i <= 200; ++i) {
    const double s = 0.001 * i;
    curl.points.emplace_back(0.005 * std::sin(2.0 * std::numbers::pi * s / 0.02), head->scalpBounds().max.y() + 0.005 + 0.5 * s, 0.0);
  }
  doc.curves.push_back(curl);
  const auto r = pipeline.run(doc, ".");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  for (const auto& p : r->allStrands().points) ASSERT_TRUE(p.allFinite());
}

}  // namespace
}  // namespace hf

namespace hf {
namespace {

/// For every straight and curl curve of `doc`: its wisp (curveWisp), whose master starts at the
/// curve's root, and the report's figures (issue 9, item 10: curveFidelityOf): the mean distance
/// of its grown master (before curling and edits) from the curve (a curl's centre curve) under
/// `limit`, hair along at least 90 % of it, and a curl's realised A and P within 10 % of the
/// fitted ones; every ponytail gathers at least 90 % of the masters it pulls through its tie.
/// `looser` gives some curves a larger mean-distance limit. No curve runs inside the head
/// (§2.1.1's plane through a stroke's root can cut it, and a curve of points can dip into it:
/// liftOffHead puts those points just outside); one that did could not be followed by hair,
/// which stays outside: it is returned, not measured.
std::vector<std::size_t> expectEveryCurveHasItsHair(const HairstyleDocument& doc, const std::filesystem::path& base,
                                                    double limit, const std::map<std::size_t, double>& looser = {}) {
  std::vector<std::size_t> insideHead;
  Pipeline pipeline;
  const auto r = pipeline.run(doc, base);
  EXPECT_TRUE(r.has_value()) << r.error().message;
  if (!r) return insideHead;
  EXPECT_EQ(r->regions->curveWisp.size(), r->curves->size());
  const std::vector<CurveFidelity> figures = curveFidelityOf(*r);
  EXPECT_EQ(figures.size(), r->curves->size());
  for (std::size_t k = 0; k < r->curves->size() && k < r->regions->curveWisp.size() && k < figures.size(); ++k) {
    const CurveGeometry& curve = (*r->curves)[k];
    const CurveFidelity& f = figures[k];
    const std::int32_t w = r->regions->curveWisp[k];
    EXPECT_GE(w, 0) << "curves[" << k << "]";
    if (curve.type == CurveType::Ponytail) {
      EXPECT_GE(f.throughTie, 0.9) << "curves[" << k << "]: of " << f.tieMasters << " masters";
      continue;
    }
    if (w < 0) continue;
    EXPECT_EQ(f.wisp, w);
    const auto wisp = static_cast<std::size_t>(w);
    EXPECT_EQ(r->grownMasters->begin(wisp)[0], r->head->closestScalpPoint(curve.points.front()).point) << "curves[" << k << "]";
    std::size_t inside = 0;
    for (const auto& p : curve.points) inside += r->head->inside(p) ? 1 : 0;
    if (inside * 20 > curve.points.size()) {
      insideHead.push_back(k);
      continue;
    }
    const auto own = looser.find(k);
    EXPECT_LT(f.meanDistance, own == looser.end() ? limit : own->second) << "curves[" << k << "]: its master (wisp " << w << ") is "
                                     << f.meanDistance * 1000.0 << " mm from it on average";
    EXPECT_GE(f.followedShare, 0.9) << "curves[" << k << "]";
    if (curve.type == CurveType::Curl) {
      EXPECT_TRUE(f.curl && f.curl->measured > 0) << "curves[" << k << "]: no curled master measured";
      if (!f.curl || f.curl->measured == 0) continue;
      EXPECT_NEAR(f.curl->realisedAmplitude, f.curl->fittedAmplitude, 0.1 * f.curl->fittedAmplitude) << "curves[" << k << "]";
      EXPECT_NEAR(f.curl->realisedFrequency, f.curl->fittedFrequency, 0.1 * f.curl->fittedFrequency) << "curves[" << k << "]";
    }
  }
  return insideHead;
}

// Issue 9 item 3: every straight and curl curve of every example style seeds a wisp whose
// master starts at the curve's root and stays within 5 mm of it (mean).
TEST(CurveWisps, EveryExampleCurveHasAMasterThatFollowsIt) {
  for (const char* name : {"fig10_straight", "fig11_ponytail", "fig12_curly", "fig13_curl", "fig13_cut", "fig13_drag",
                           "fig13_regenerate", "fig14_five_straight", "fig15_two_ponytails"}) {
    SCOPED_TRACE(name);
    const auto doc = readDocument(test::dataPath(std::string("styles/") + name + ".json"));
    ASSERT_TRUE(doc.has_value()) << doc.error().message;
    // Fig. 10's side strokes (curves 3 and 4, also in its Fig. 13 copies) run down over the
    // ears and then in under them towards the jaw: the hair, held out by the ear, falls
    // parallel to them 1 to 3 cm outside (the field gives a direction, not a place), 10.5 mm
    // on average, with hair along all of their length.
    const bool fig10 = std::string(name) == "fig10_straight" || std::string(name).rfind("fig13_", 0) == 0;
    const std::map<std::size_t, double> overTheEars =
        fig10 ? std::map<std::size_t, double>{{3, 0.012}, {4, 0.012}} : std::map<std::size_t, double>{};
    EXPECT_EQ(expectEveryCurveHasItsHair(*doc, test::dataPath("styles"), 0.005, overTheEars), std::vector<std::size_t>{});
  }
}

// Item 1 (second half): a straight curve beside a ponytail keeps its own hair: the scalp band
// near it takes no ponytail constraint, so its master follows it instead of the tie.
TEST(CurveWisps, AStraightCurveBesideAPonytailKeepsItsHair) {
  auto doc = readDocument(test::dataPath("styles/fig11_ponytail.json"));
  ASSERT_TRUE(doc.has_value()) << doc.error().message;
  const auto head = test::mannequinHeadModel();
  doc->curves.push_back(test::fallingCurve(*head, 90, 0, 0.12));
  doc->curves.push_back(test::fallingCurve(*head, -90, 0, 0.12));
  EXPECT_TRUE(expectEveryCurveHasItsHair(*doc, test::dataPath("styles"), 0.005).empty());
}

// Item 4: the grid covers every curve: in the Fig. 10 example no master stops at the grid's edge
// (76 of 100 did, their hair ending on a line 5 to 10 cm above their curves' ends), and each
// curve's master ends within 3 cm of the height of the curve's end; within 3.5 cm of the end
// itself (curves 3 and 4 end 3.2 cm off theirs: their hair is held out by the ears, see
// EveryExampleCurveHasAMasterThatFollowsIt).
TEST(CurveWisps, Fig10HairReachesItsCurvesEnds) {
  const auto doc = readDocument(test::dataPath("styles/fig10_straight.json"));
  ASSERT_TRUE(doc.has_value()) << doc.error().message;
  Pipeline pipeline;
  const auto r = pipeline.run(*doc, test::dataPath("styles"));
  ASSERT_TRUE(r.has_value()) << r.error().message;
  std::size_t leftGrid = 0;
  for (const auto stop : r->grownMasters->stop) leftGrid += stop == StopReason::LeftGrid ? 1 : 0;
  EXPECT_EQ(leftGrid, 0u);
  for (std::size_t k = 0; k < r->curves->size(); ++k) {
    const auto w = static_cast<std::size_t>(r->regions->curveWisp[k]);
    const Eigen::Vector3d end = r->grownMasters->begin(w)[r->grownMasters->size(w) - 1];
    const Eigen::Vector3d curveEnd = (*r->curves)[k].points.back();
    EXPECT_LT(std::abs(end.y() - curveEnd.y()), 0.03) << "curves[" << k << "]";
    EXPECT_LT((end - curveEnd).norm(), 0.035) << "curves[" << k << "]";
  }
}

// The regions follow the curves: moving a curve's root moves its wisp's centre (the regions
// cache keyed only on count, members and seed, and kept the old centres).
TEST(CurveWisps, MovingACurveMovesItsWisp) {
  const auto head = test::mannequinHeadModel();
  HairstyleDocument doc = fourCurves(30, 2);
  Pipeline pipeline;
  const auto first = pipeline.run(doc, ".");
  ASSERT_TRUE(first.has_value()) << first.error().message;
  doc.curves[1] = test::fallingCurve(*head, 100);
  const auto second = pipeline.run(doc, ".");
  ASSERT_TRUE(second.has_value()) << second.error().message;
  EXPECT_TRUE(second->recomputed[static_cast<std::size_t>(Stage::Regions)]);
  const auto w = static_cast<std::size_t>(second->regions->curveWisp[1]);
  EXPECT_EQ(second->regions->centres[w], head->closestScalpPoint((*second->curves)[1].points.front()).point);
  EXPECT_NE(second->regions->centres[w], first->regions->centres[static_cast<std::size_t>(first->regions->curveWisp[1])]);
  EXPECT_EQ(second->masters->begin(w)[0], second->regions->centres[w]);
}

// A curve rooted on the scalp that reaches so far that the grid over it would pass the node
// limit is one line naming it, how far it reaches, and the limit.
TEST(CurveWisps, ACurveReachingTooFarIsAnErrorNamingIt) {
  const auto head = test::mannequinHeadModel();
  HairstyleDocument doc = fourCurves(10, 2);
  doc.grid.cell = 0.005;
  HairCurve far = test::fallingCurve(*head, 45);
  far.points.push_back(far.points.back() - 6.0 * Eigen::Vector3d::UnitY());
  doc.curves.insert(doc.curves.begin() + 2, far);
  Pipeline pipeline;
  const auto r = pipeline.run(doc, ".");
  ASSERT_FALSE(r.has_value());
  const std::string& m = r.error().message;
  EXPECT_EQ(m.rfind("curves[2]: reaches 6.", 0), 0u) << m;
  EXPECT_NE(m.find(" m below the scalp; the grid at cell 5 mm would need "), std::string::npos) << m;
  EXPECT_NE(m.find(" nodes (limit 8388608): shorten the curve or use a larger grid.cell"), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos);
}

}  // namespace
}  // namespace hf
