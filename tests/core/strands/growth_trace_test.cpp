// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/growth_trace.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "hf/io/document_io.h"
#include "hf/pipeline.h"
#include "hf/pipeline_trace.h"
#include "support/builders.h"

namespace hf {
namespace {

/// Rounding allowed in a sum of at most 8 normalised weights, and in v(p) rebuilt from them.
constexpr double kWeightSumTol = 1e-12;
constexpr double kVectorTol = 1e-12;
/// A projected direction lies in the tangent plane up to rounding.
constexpr double kTangentTol = 1e-9;

/// Bit-for-bit equality of a trace's points and strand `s` of `set`.
bool samePoints(const GrowthTrace& trace, const StrandSet& set, std::size_t s) {
  const std::vector<Eigen::Vector3d> points = trace.points();
  return points.size() == set.size(s) && std::equal(points.begin(), points.end(), set.begin(s));
}

/// The step invariants every trace keeps: weights >= 0 summing to 1, v(p) their weighted sum
/// of the node vectors, the nodes' positions and vectors the field's, |v(p)| = magnitude, and
/// the collision rule's directions unit length.
void expectStepInvariants(const GrowthTrace& trace, const VectorField& field) {
  for (std::size_t k = 0; k < trace.steps.size(); ++k) {
    SCOPED_TRACE(testing::Message() << "step " << k);
    const TraceStep& step = trace.steps[k];
    EXPECT_EQ(step.nodes.size(), static_cast<std::size_t>(step.sample.count));
    double sum = 0.0;
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (const TraceNode& node : step.nodes) {
      EXPECT_GE(node.weight, 0.0);
      EXPECT_LE(node.weight, 1.0);
      EXPECT_EQ(node.position, field.grid.position(node.index));
      EXPECT_EQ(node.vector, field.vectors[static_cast<std::size_t>(node.index)].cast<double>());
      EXPECT_GE(field.hops[static_cast<std::size_t>(node.index)], 0) << "a blocked or unreached node was used";
      sum += node.weight;
      v += node.weight * node.vector;
    }
    if (!step.nodes.empty()) {
      EXPECT_NEAR(sum, 1.0, kWeightSumTol);
    }
    EXPECT_NEAR((v - step.sample.vector).norm(), 0.0, kVectorTol);
    EXPECT_EQ(step.magnitude, step.sample.vector.norm());
    EXPECT_EQ(step.sample.vector, field.sample(step.p, trace.options.sampling));
    if (step.sawSurface) {
      EXPECT_NEAR(step.before.norm(), 1.0, kTangentTol);
      if (!step.projected) {
        EXPECT_EQ(step.after, step.before);
      }
    }
  }
  ASSERT_FALSE(trace.steps.empty());
  if (trace.stop == StopReason::WeakField) {
    EXPECT_LT(trace.steps.back().magnitude, trace.options.stop);
  }
  for (std::size_t k = 0; k + 1 < trace.steps.size(); ++k) {
    EXPECT_GE(trace.steps[k].magnitude, trace.options.stop) << "step " << k << " went on below s";
  }
}

/// Traces every wisp of a run: each trace is the master growMasters grows from its root, bit for
/// bit (the run's grownMasters unless the ponytail stage gathered it), with its stop reason.
/// Returns the number of gathered masters.
std::size_t expectTracesAreTheMasters(const PipelineResult& r) {
  const std::size_t wisps = r.regions->centres.size();
  std::vector<std::int32_t> ids(wisps);
  for (std::size_t w = 0; w < wisps; ++w) ids[w] = static_cast<std::int32_t>(w);
  const StrandSet grown = growMasters(*r.field, *r.samples, r.regions->centres, ids, r.grow);
  std::size_t gathered = 0;
  for (std::size_t w = 0; w < wisps; ++w) {
    SCOPED_TRACE(testing::Message() << "wisp " << w);
    const auto traced = traceWisp(r, w);
    EXPECT_TRUE(traced.has_value());
    if (!traced) continue;
    EXPECT_EQ(traced->wisp, w);
    EXPECT_TRUE(samePoints(traced->trace, grown, w));
    EXPECT_EQ(traced->trace.stop, grown.stop[w]);
    EXPECT_EQ(traced->trace.stop, r.grownMasters->stop[w]);
    EXPECT_EQ(samePoints(traced->trace, *r.grownMasters, w), !traced->gathered);
    gathered += traced->gathered ? 1 : 0;
    expectStepInvariants(traced->trace, *r.field);
  }
  return gathered;
}

Expected<PipelineResult> runStyle(const std::string& name, Pipeline& pipeline) {
  auto doc = readDocument(test::dataPath("styles/" + name));
  if (!doc) return Unexpected{doc.error()};
  return pipeline.run(*doc, test::dataPath("styles"));
}

TEST(GrowthTrace, SampleWithWeightsGivesTheSampleBitForBit) {
  Pipeline pipeline;
  HairstyleDocument doc = test::documentWith({test::fallingCurve(*test::mannequinHeadModel(), 0)}, 10, 2);
  const auto r = pipeline.run(doc, ".");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  const VectorField& field = *r->field;
  std::mt19937 rng(7);
  const Eigen::Vector3d lo = field.grid.origin;
  const Eigen::Vector3d span = field.grid.cell * Eigen::Vector3d(field.grid.dims[0] - 1, field.grid.dims[1] - 1,
                                                                 field.grid.dims[2] - 1);
  std::uniform_real_distribution<double> unit(-0.05, 1.05);  // a few points outside the grid
  int outside = 0, partial = 0;
  for (const Sampling sampling : {Sampling::InverseDistance, Sampling::Trilinear}) {
    for (int i = 0; i < 2000; ++i) {
      const Eigen::Vector3d p = lo + Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).cwiseProduct(span);
      const VectorField::WeightedSample s = field.sampleWithWeights(p, sampling);
      ASSERT_EQ(s.vector, field.sample(p, sampling)) << "at " << p.transpose();
      double sum = 0.0;
      Eigen::Vector3d v = Eigen::Vector3d::Zero();
      for (int n = 0; n < s.count; ++n) {
        const auto c = static_cast<std::size_t>(n);
        EXPECT_GE(s.weight[c], 0.0);
        sum += s.weight[c];
        v += s.weight[c] * field.vectors[static_cast<std::size_t>(s.node[c])].cast<double>();
      }
      if (s.count == 0) {
        EXPECT_EQ(s.vector, Eigen::Vector3d::Zero());
        outside += field.grid.contains(p) ? 0 : 1;
      } else {
        EXPECT_NEAR(sum, 1.0, kWeightSumTol);
        EXPECT_NEAR((v - s.vector).norm(), 0.0, kVectorTol);
        partial += s.count < 8 ? 1 : 0;
      }
    }
  }
  EXPECT_GT(outside, 0) << "the sample set should reach outside the grid";
  EXPECT_GT(partial, 0) << "and cells with blocked or unreached corners";
  // At a node, equation (2) takes that node's vector alone.
  const std::int64_t node = field.grid.index(field.grid.dims[0] / 2, field.grid.dims[1] / 2, field.grid.dims[2] - 2);
  const VectorField::WeightedSample at = field.sampleWithWeights(field.grid.position(node), Sampling::InverseDistance);
  if (field.hops[static_cast<std::size_t>(node)] >= 0) {
    ASSERT_EQ(at.count, 1);
    EXPECT_EQ(at.node[0], node);
    EXPECT_EQ(at.weight[0], 1.0);
  }
}

TEST(GrowthTrace, TracesAreTheGrownMastersOfTheExampleStyles) {
  for (const char* name : {"fig14_five_straight.json", "fig10_straight.json", "fig12_curly.json"}) {
    SCOPED_TRACE(name);
    Pipeline pipeline;
    const auto r = runStyle(name, pipeline);
    ASSERT_TRUE(r.has_value()) << r.error().message;
    EXPECT_EQ(expectTracesAreTheMasters(*r), 0u) << "no ponytail: every trace is its grownMasters master";
  }
}

TEST(GrowthTrace, PonytailTracesAreTheMastersBeforeTheyAreGathered) {
  Pipeline pipeline;
  const auto r = runStyle("fig11_ponytail.json", pipeline);
  ASSERT_TRUE(r.has_value()) << r.error().message;
  const std::size_t gathered = expectTracesAreTheMasters(*r);
  EXPECT_GT(gathered, 0u) << "the tie gathers masters (in fig11 every one passes it)";
}

TEST(GrowthTrace, MannequinTracesAreTheGrownMasters) {
  const auto head = test::mannequinHeadModel();
  Pipeline pipeline;
  const auto r = pipeline.run(test::documentWith({test::fallingCurve(*head, 0), test::fallingCurve(*head, 90),
                                                  test::fallingCurve(*head, -90), test::fallingCurve(*head, 180, 45, 0.08)},
                                                 40, 2),
                              ".");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_EQ(expectTracesAreTheMasters(*r), 0u);
}

TEST(GrowthTrace, RealHeadTracesAreTheGrownMasters) {
  HF_REQUIRE_SHARED_HEADS();
  for (const char* name : {"lps_head.obj", "ponytail_head.obj"}) {
    SCOPED_TRACE(name);
    const auto head = test::sharedHeadModel(name);
    HairstyleDocument doc = test::documentWith(
        {test::fallingCurve(*head, 0), test::fallingCurve(*head, 120), test::fallingCurve(*head, -90)}, 40, 2);
    doc.head.mesh = test::sharedHead(name).string();
    Pipeline pipeline;
    const auto r = pipeline.run(doc, ".");
    ASSERT_TRUE(r.has_value()) << r.error().message;
    EXPECT_EQ(expectTracesAreTheMasters(*r), 0u);
  }
}

TEST(GrowthTrace, WeakFieldStopEndsOnAStepBelowS) {
  const auto head = test::sphereHead();
  const HeadSamples samples(head, Grid::covering(head->scalpBounds(), 0.01, 0.1));
  const VectorField weak = test::uniformField(samples, Eigen::Vector3f(0.0f, 0.01f, 0.0f));
  GrowOptions options;
  const GrowthTrace trace = traceGrowth(weak, samples, {0.0, 0.3, 0.0}, options);
  EXPECT_EQ(trace.stop, StopReason::WeakField);
  ASSERT_EQ(trace.steps.size(), 1u);
  EXPECT_LT(trace.steps.back().magnitude, options.stop);
  EXPECT_FALSE(trace.steps.back().sawSurface) << "a weak field stops before the collision rule";
  expectStepInvariants(trace, weak);
}

TEST(GrowthTrace, ExampleStyleWeakFieldStopsEndBelowS) {
  Pipeline pipeline;
  const auto r = runStyle("fig14_five_straight.json", pipeline);
  ASSERT_TRUE(r.has_value()) << r.error().message;
  std::size_t weak = 0;
  for (std::size_t w = 0; w < r->regions->centres.size(); ++w) {
    const auto traced = traceWisp(*r, w);
    ASSERT_TRUE(traced.has_value());
    if (traced->trace.stop != StopReason::WeakField) continue;
    ++weak;
    EXPECT_LT(traced->trace.steps.back().magnitude, r->grow.stop) << "wisp " << w;
    EXPECT_GT(traced->trace.steps.size(), 1u) << "wisp " << w;
  }
  EXPECT_GT(weak, 0u) << "fig14's masters mostly end where the field fades";
}

TEST(GrowthTrace, ProjectionNearTheScalpFollowsTheTangentPlane) {
  const auto head = test::sphereHead();
  const HeadSamples samples(head, Grid::covering(head->scalpBounds(), 0.008, 0.12));
  // Gravity: straight down, so hair on the crown is pressed onto the head.
  const VectorField field = test::uniformField(samples, Eigen::Vector3f(0.0f, -1.0f, 0.0f));
  GrowOptions options;
  options.maxNodes = 80;
  const Eigen::Vector3d root = head->closestScalpPoint(Eigen::Vector3d(0.05, 0.4, 0.0)).point;
  const GrowthTrace trace = traceGrowth(field, samples, root, options);
  expectStepInvariants(trace, field);
  std::size_t projected = 0;
  for (std::size_t k = 0; k < trace.steps.size(); ++k) {
    const TraceStep& step = trace.steps[k];
    if (!step.projected) continue;
    ++projected;
    const Eigen::Vector3d& n = step.surface.normal;
    EXPECT_LT(step.surface.signedDistance, options.step) << "step " << k << ": projected only closer than l";
    EXPECT_LT(step.before.dot(n), 0.0) << "step " << k << ": projected only when pointing inward";
    EXPECT_NEAR(step.after.dot(n), 0.0, kTangentTol) << "step " << k;
    EXPECT_NEAR(step.after.norm(), 1.0, kTangentTol) << "step " << k;
    if (k + 1 < trace.steps.size() && !step.pushed) {
      EXPECT_NEAR((trace.steps[k + 1].p - (step.p + options.step * step.after)).norm(), 0.0, 1e-15);
    }
  }
  EXPECT_GT(projected, 5u) << "a strand pressed onto the crown slides over the tangent plane";
  // The plain call grows the same strand.
  const GrownStrand grown = growStrand(field, samples, root, options);
  EXPECT_EQ(grown.points, trace.points());
  EXPECT_EQ(grown.stop, trace.stop);
}

TEST(GrowthTrace, MaxNodesTracesTheLastNodeToo) {
  const auto head = test::sphereHead();
  const HeadSamples samples(head, Grid::covering(head->scalpBounds(), 0.01, 0.1));
  const VectorField strong = test::uniformField(samples, Eigen::Vector3f(1.0f, 0.0f, 0.0f));
  GrowOptions options;
  options.maxNodes = 5;
  const GrowthTrace trace = traceGrowth(strong, samples, {0.0, 0.3, 0.0}, options);
  EXPECT_EQ(trace.stop, StopReason::MaxNodes);
  ASSERT_EQ(trace.steps.size(), 5u);
  EXPECT_FALSE(trace.steps.back().sawSurface) << "the growth never took a step from the last node";
  EXPECT_GT(trace.steps.back().magnitude, 0.0);
  expectStepInvariants(trace, strong);
  options.maxNodes = 1;
  EXPECT_EQ(traceGrowth(strong, samples, {0.0, 0.3, 0.0}, options).steps.size(), 1u);
}

TEST(GrowthTrace, StreamlineFromARootIsThatRootsMaster) {
  Pipeline pipeline;
  const auto r = runStyle("fig14_five_straight.json", pipeline);
  ASSERT_TRUE(r.has_value()) << r.error().message;
  for (std::size_t w = 0; w < r->grownMasters->strandCount(); ++w) {
    const GrownStrand line = growStrand(*r->field, *r->samples, r->regions->centres[w], r->grow);
    ASSERT_EQ(line.points.size(), r->grownMasters->size(w)) << "wisp " << w;
    EXPECT_TRUE(std::equal(line.points.begin(), line.points.end(), r->grownMasters->begin(w))) << "wisp " << w;
    EXPECT_EQ(line.stop, r->grownMasters->stop[w]);
  }
  // From a point off the scalp: a streamline of l-long segments.
  const Eigen::Vector3d seed = r->regions->centres[0] + 0.02 * Eigen::Vector3d::UnitZ();
  const GrownStrand line = growStrand(*r->field, *r->samples, seed, r->grow);
  EXPECT_EQ(line.points.front(), seed);
  for (std::size_t k = 1; k < line.points.size(); ++k) {
    EXPECT_NEAR((line.points[k] - line.points[k - 1]).norm(), r->grow.step, 1e-9);
  }
}

TEST(GrowthTrace, WispOutOfRangeIsNamedWithTheValidRange) {
  Pipeline pipeline;
  const auto r = runStyle("fig14_five_straight.json", pipeline);
  ASSERT_TRUE(r.has_value()) << r.error().message;
  const std::size_t count = r->regions->centres.size();
  const auto bad = traceWisp(*r, count);
  ASSERT_FALSE(bad.has_value());
  EXPECT_EQ(bad.error().message, "wisp " + std::to_string(count) + ": the hairstyle has " + std::to_string(count) +
                                     " wisps (0 to " + std::to_string(count - 1) + ")");
}

}  // namespace
}  // namespace hf
