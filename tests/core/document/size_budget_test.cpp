// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/document/size_budget.h"

#include <gtest/gtest.h>

#include "hf/geometry/grid.h"
#include "hf/pipeline.h"
#include "support/builders.h"

namespace hf {
namespace {

/// A document on the built-in head with K wisps of N strands of at most `maxNodes` nodes.
HairstyleDocument sized(int wisps, int strands, int maxNodes) {
  const auto head = test::mannequinHeadModel();
  HairstyleDocument doc = test::documentWith({test::fallingCurve(*head, 0), test::fallingCurve(*head, 90)}, wisps, strands);
  doc.growth.maxNodes = maxNodes;
  return doc;
}

/// The largest growth.max_nodes that K x N fits in the budget (without a grid), by search.
int largestMaxNodes(int wisps, int strands) {
  int fits = 0;
  for (int step = 1 << 16; step > 0; step /= 2) {
    if (checkSizeBudget(sized(wisps, strands, fits + step))) fits += step;
  }
  return fits;
}

// The document: inside every other limit, about 5 GB when grown and written. Refused
// with one line naming the key and the limit, by run() too, before it loads or allocates
// anything (were it to build the strands, this test would take a minute and gigabytes).
TEST(SizeBudget, OverTheBudgetIsRefusedBeforeAnythingIsBuilt) {
  const HairstyleDocument doc = sized(20000, 100, 25);
  const auto valid = Pipeline::validate(doc);
  ASSERT_FALSE(valid.has_value());
  const std::string& message = valid.error().message;
  EXPECT_EQ(valid.error().code, ErrorCode::BadParameter);
  EXPECT_EQ(message.rfind("wisps.count: 20000 wisps x 100 strands x 25 nodes need up to about ", 0), 0u) << message;
  EXPECT_NE(message.find(", over the 4.0 GB limit (lower wisps.count, wisps.strands or growth.max_nodes)"),
            std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
  Pipeline pipeline;
  const auto run = pipeline.run(doc, ".");
  ASSERT_FALSE(run.has_value());
  EXPECT_EQ(run.error().message, message);
}

// The budget's edge: one more node per strand tips it over, and the message then names the
// factor farthest above its default.
TEST(SizeBudget, JustUnderPassesJustOverIsRefused) {
  const int edge = largestMaxNodes(20000, 100);
  ASSERT_GT(edge, 1);
  EXPECT_LE(estimateMemory(sized(20000, 100, edge)).total(), kMemoryBudgetBytes);
  EXPECT_TRUE(Pipeline::validate(sized(20000, 100, edge)).has_value());
  const auto over = Pipeline::validate(sized(20000, 100, edge + 1));
  ASSERT_FALSE(over.has_value());
  EXPECT_EQ(over.error().message.rfind("wisps.count: ", 0), 0u) << over.error().message;
  const auto longStrands = Pipeline::validate(sized(100, 100, largestMaxNodes(100, 100) + 1));
  ASSERT_FALSE(longStrands.has_value());
  EXPECT_EQ(longStrands.error().message.rfind("growth.max_nodes: 100 wisps x 100 strands x ", 0), 0u)
      << longStrands.error().message;
}

// Only strands actually grown count: wisps.density thins every wisp before anything is built.
TEST(SizeBudget, DensityThinsTheEstimate) {
  HairstyleDocument doc = sized(20000, 100, 25);
  doc.wisps.density = 0.5;
  const MemoryEstimate e = estimateMemory(doc);
  EXPECT_EQ(e.strands, 20000 * 50);
  EXPECT_EQ(e.nodes, 20000LL * 50 * 25);
  EXPECT_TRUE(Pipeline::validate(doc).has_value());
}

// A small document that runs: the estimate bounds what it really holds, strand by strand.
TEST(SizeBudget, EstimateBoundsWhatASmallDocumentHolds) {
  const HairstyleDocument doc = sized(200, 20, 40);
  Pipeline pipeline;
  const auto run = pipeline.run(doc, ".");
  ASSERT_TRUE(run.has_value()) << run.error().message;
  const MemoryEstimate e = estimateMemory(doc, run->samples->grid().nodeCount());
  EXPECT_EQ(e.strands, 200 * 20);
  EXPECT_EQ(e.nodes, 200 * 20 * 40);
  const StrandSet all = run->allStrands();
  EXPECT_LE(all.pointCount(), static_cast<std::size_t>(e.nodes));
  EXPECT_GE(e.strandBytes + e.regionBytes,
            static_cast<double>(run->masters->memoryBytes() + run->members->memoryBytes() + all.memoryBytes()));
}

// The pipeline checks again with the real grid before it samples the head: a grid near its
// node cap plus strands that fit alone go over together, and the message names the grid, over
// the box the pipeline covers (the scalp's grown to hold the curves: this one, 7 cm beside it).
TEST(SizeBudget, TheGridCountsOnceTheHeadIsKnown) {
  const auto head = test::mannequinHeadModel();
  HairstyleDocument doc = sized(20000, 100, 1);
  doc.grid.cell = 0.0024;
  std::vector<CurveGeometry> curves;
  CurveOptions curveOptions;
  curveOptions.spacing = 0.5 * doc.grid.cell;
  for (std::size_t i = 0; i < doc.curves.size(); ++i) curves.push_back(*buildCurveGeometry(doc.curves[i], i, *head, doc.field, curveOptions));
  const Box3 covered = fieldGridBox(head->scalpBounds(), curves, doc.grid.cell, doc.grid.padding);
  const std::int64_t nodes = gridNodesFor(doc, covered);
  EXPECT_GT(nodes, gridNodesFor(doc, *head));
  EXPECT_EQ(nodes, Grid::covering(covered, doc.grid.cell, doc.grid.padding, kMaxGridNodes).nodeCount());
  EXPECT_GT(nodes, kMaxGridNodes / 2);
  const int alone = largestMaxNodes(20000, 100);
  doc.growth.maxNodes = alone;
  ASSERT_TRUE(Pipeline::validate(doc).has_value());
  const auto together = checkSizeBudget(doc, covered);
  ASSERT_FALSE(together.has_value());
  EXPECT_NE(together.error().message.find(" and a field grid of " + std::to_string(nodes) + " nodes need up to about "),
            std::string::npos) << together.error().message;
  Pipeline pipeline;
  const auto run = pipeline.run(doc, ".");
  ASSERT_FALSE(run.has_value());
  EXPECT_EQ(run.error().message, together.error().message);
}

// Issue 11: field.method "laplace" keeps the propagated field and CG's vectors beside the grid
// (measured 310 B a node): the estimate counts them, so the solve cannot take the budget by surprise.
TEST(SizeBudget, TheLaplaceSolveCountsItsVectors) {
  HairstyleDocument doc = sized(1000, 10, 10);
  constexpr std::int64_t kNodes = 8'000'000;
  const MemoryEstimate propagated = estimateMemory(doc, kNodes);
  doc.field.method = FieldMethod::Laplace;
  const MemoryEstimate laplace = estimateMemory(doc, kNodes);
  EXPECT_DOUBLE_EQ(laplace.gridBytes - propagated.gridBytes, 320.0 * static_cast<double>(kNodes));
  EXPECT_EQ(laplace.strandBytes, propagated.strandBytes);
  EXPECT_LT(laplace.total(), kMemoryBudgetBytes);  // the largest grid alone still fits
}

// A grid over its node cap is the grid's error, not the budget's, even with many strands.
TEST(SizeBudget, AGridOverItsCapIsLeftToTheGridCheck) {
  const auto head = test::mannequinHeadModel();
  HairstyleDocument doc = sized(20000, 100, 1);
  doc.grid.cell = 0.0001;
  doc.growth.maxNodes = largestMaxNodes(20000, 100);
  EXPECT_TRUE(checkSizeBudget(doc, *head).has_value());
  Pipeline pipeline;
  const auto run = pipeline.run(doc, ".");
  ASSERT_FALSE(run.has_value());
  EXPECT_EQ(run.error().message.rfind("grid.cell: a grid of ", 0), 0u) << run.error().message;
}

}  // namespace
}  // namespace hf
