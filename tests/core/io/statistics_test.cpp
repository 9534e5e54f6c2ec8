// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/io/statistics.h"

#include <gtest/gtest.h>

#include <memory>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "hf/pipeline.h"
#include "support/builders.h"

namespace hf {
namespace {

constexpr double kCellTol = 1e-12;

/// A straight strand of `nodes` points.
std::vector<Eigen::Vector3d> strandOf(std::size_t nodes) {
  std::vector<Eigen::Vector3d> points;
  for (std::size_t k = 0; k < nodes; ++k) points.emplace_back(0.0, -0.01 * static_cast<double>(k), 0.0);
  return points;
}

/// A hand-made result: 3 masters (5, 1 and 4 nodes), 4 members (3, 3, 1 and 2 nodes), a 2 x 3 x 2
/// field with 2 constrained nodes, 3 more reached, 4 inside the head and 3 unreached, 2 curves
/// and 3 regions.
PipelineResult handMadeResult() {
  PipelineResult result;
  StrandSet masters;
  masters.add(strandOf(5), 0, true, StopReason::WeakField);
  masters.add(strandOf(1), 1, true, StopReason::Collision);
  masters.add(strandOf(4), 2, true, StopReason::WeakField);
  StrandSet members;
  members.add(strandOf(3), 0, false, StopReason::MemberLength);
  members.add(strandOf(3), 0, false, StopReason::Cut);
  members.add(strandOf(1), 1, false, StopReason::Collision);
  members.add(strandOf(2), 2, false, StopReason::MemberLength);
  result.masters = std::make_shared<const StrandSet>(std::move(masters));
  result.members = std::make_shared<const StrandSet>(std::move(members));

  VectorField field;
  field.grid.dims = {2, 3, 2};
  field.grid.cell = 0.004;
  field.hops = {0, 0, 1, 2, 1, VectorField::kBlocked, VectorField::kBlocked, VectorField::kBlocked,
                VectorField::kBlocked, VectorField::kUnreached, VectorField::kUnreached,
                VectorField::kUnreached};
  field.constrained = {1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  result.field = std::make_shared<const VectorField>(std::move(field));
  result.curves = std::make_shared<const std::vector<CurveGeometry>>(2);
  WispRegions regions;
  regions.centres.resize(3, Eigen::Vector3d::Zero());
  result.regions = std::make_shared<const WispRegions>(std::move(regions));
  return result;
}

TEST(Statistics, CountsStrandsNodesStopsAndFieldNodesOfAHandMadeResult) {
  const RunStatistics s = statisticsOf(handMadeResult());
  EXPECT_EQ(s.wisps, 3u);
  EXPECT_EQ(s.masters, 3u);
  EXPECT_EQ(s.members, 4u);
  EXPECT_EQ(s.strands, 7u);
  EXPECT_EQ(s.masterNodes, 10u);  // 5 + 1 + 4
  EXPECT_EQ(s.memberNodes, 9u);   // 3 + 3 + 1 + 2
  EXPECT_EQ(s.nodes, 19u);
  EXPECT_EQ(s.curves, 2u);

  const StopTally masterStops{2, 0, 0, 1, 0, 0};
  const StopTally memberStops{0, 0, 0, 1, 2, 1};
  const StopTally stops{2, 0, 0, 2, 2, 1};
  EXPECT_EQ(s.masterStops, masterStops);
  EXPECT_EQ(s.memberStops, memberStops);
  EXPECT_EQ(s.stops, stops);

  // The two one-node strands stopped at their root and are left out of the strand files.
  EXPECT_EQ(s.exported.strands, 5u);
  EXPECT_EQ(s.exported.points, 17u);
  EXPECT_EQ(s.exported.rootOnly, 2u);

  const std::array<int, 3> dims{2, 3, 2};
  EXPECT_EQ(s.field.dims, dims);
  EXPECT_NEAR(s.field.cell, 0.004, kCellTol);
  EXPECT_EQ(s.field.nodes, 12u);
  EXPECT_EQ(s.field.constrained, 2u);
  EXPECT_EQ(s.field.reached, 5u);
  EXPECT_EQ(s.field.blocked, 4u);
}

TEST(Statistics, StagesTheResultLacksCountAsEmpty) {
  const RunStatistics s = statisticsOf(PipelineResult{});
  EXPECT_EQ(s.wisps, 0u);
  EXPECT_EQ(s.strands, 0u);
  EXPECT_EQ(s.nodes, 0u);
  EXPECT_EQ(s.curves, 0u);
  EXPECT_EQ(s.field.nodes, 0u);
  EXPECT_NEAR(s.field.cell, 0.0, kCellTol);
  EXPECT_EQ(s.stops, StopTally{});

  // Without regions the wisps are the masters.
  PipelineResult noRegions = handMadeResult();
  noRegions.regions = nullptr;
  EXPECT_EQ(statisticsOf(noRegions).wisps, 3u);
}

TEST(Statistics, SmallRunOnTheMannequinAddsUp) {
  const auto head = test::mannequinHeadModel();
  const HairstyleDocument document =
      test::documentWith({test::fallingCurve(*head, 0), test::fallingCurve(*head, 90)}, 12, 4);
  Pipeline pipeline;
  auto result = pipeline.run(document, ".");
  ASSERT_TRUE(result.has_value()) << result.error().message;
  const RunStatistics s = statisticsOf(*result);

  EXPECT_EQ(s.wisps, 12u);
  EXPECT_EQ(s.masters, 12u);
  EXPECT_EQ(s.members, result->members->strandCount());
  EXPECT_GT(s.members, 0u);
  EXPECT_EQ(s.strands, result->allStrands().strandCount());
  EXPECT_EQ(s.nodes, result->allStrands().pointCount());
  EXPECT_EQ(s.masterNodes, result->masters->pointCount());
  EXPECT_EQ(s.curves, 2u);
  // Every strand has one stop reason.
  EXPECT_EQ(std::accumulate(s.masterStops.begin(), s.masterStops.end(), std::size_t{0}), s.masters);
  EXPECT_EQ(std::accumulate(s.memberStops.begin(), s.memberStops.end(), std::size_t{0}), s.members);
  EXPECT_EQ(s.exported.strands + s.exported.rootOnly, s.strands);
  // The two curves constrain nodes, and equation (1) reaches at least those.
  EXPECT_GT(s.field.constrained, 0u);
  EXPECT_GE(s.field.reached, s.field.constrained);
  EXPECT_GT(s.field.blocked, 0u);
  EXPECT_EQ(s.field.nodes, static_cast<std::size_t>(result->field->grid.nodeCount()));
  EXPECT_LE(s.field.reached + s.field.blocked, s.field.nodes);
}

}  // namespace
}  // namespace hf
