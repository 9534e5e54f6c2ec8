// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/members.h"

#include <gtest/gtest.h>

#include <iostream>
#include <numbers>

#include "hf/exception.h"
#include "hf/io/document_io.h"
#include "hf/pipeline.h"
#include "support/builders.h"

namespace hf {
namespace {

constexpr double kTol = 1e-9;

struct OneWisp {
  std::shared_ptr<const HeadModel> head = test::sphereHead();
  HeadSamples samples{head, Grid::covering(head->scalpBounds(), 0.01, 0.15)};
  StrandSet masters;
  WispRegions regions;
  OneWisp() {
    // A straight master going up from the crown, members around its root on the scalp.
    const Eigen::Vector3d root(0.0, 0.3, 0.0);
    std::vector<Eigen::Vector3d> m;
    for (int k = 0; k < 30; ++k) m.push_back(root + Eigen::Vector3d(0, 0.005 * k, 0));
    masters.add(m, 0, true, StopReason::WeakField);
    regions.centres = {root};
    regions.centreNormals = {Eigen::Vector3d::UnitY()};
    for (int i = 0; i < 12; ++i) {
      const double a = 2.0 * std::numbers::pi * i / 12.0;
      regions.memberRoots.push_back(head->closestScalpPoint(root + 0.01 * Eigen::Vector3d(std::cos(a), 0, std::sin(a))).point);
    }
    regions.memberOffsets = {0, 12};
  }
};

TEST(Members, LengthsWithinSpreadAndRootsKept) {
  OneWisp w;
  MemberOptions options;
  options.lengthSpread = 10;
  const StrandSet members = buildMembers(w.masters, w.regions, w.samples, options);
  ASSERT_EQ(members.strandCount(), 12u);
  bool someShorter = false;
  for (std::size_t s = 0; s < members.strandCount(); ++s) {
    EXPECT_GE(members.size(s), 20u);
    EXPECT_LE(members.size(s), 30u);
    someShorter = someShorter || members.size(s) < 30u;
    EXPECT_EQ(members.begin(s)[0], w.regions.memberRoots[s]);
    EXPECT_EQ(members.wisp[s], 0);
    EXPECT_EQ(members.master[s], 0);
    for (std::size_t k = 1; k < members.size(s); ++k) EXPECT_FALSE(w.head->inside(members.begin(s)[k]));
  }
  EXPECT_TRUE(someShorter);
}

TEST(Members, DeviationScalesTheRootOffset) {
  OneWisp w;
  MemberOptions options;
  options.lengthSpread = 0;
  options.deviation = {{0.0, 1.0}, {1.0, 3.0}};  // d(s) = 2 s + 1
  const StrandSet members = buildMembers(w.masters, w.regions, w.samples, options);
  const Eigen::Vector3d* master = w.masters.begin(0);
  for (std::size_t s = 0; s < members.strandCount(); ++s) {
    // The master leaves the scalp along its normal: the root offset's small part along the
    // master is a shift along it, the rest is scaled by d(s).
    const Eigen::Vector3d r0 = members.begin(s)[0] - master[0];
    const Eigen::Vector3d along = r0.dot(Eigen::Vector3d::UnitY()) * Eigen::Vector3d::UnitY();
    for (std::size_t k = 1; k < members.size(s); ++k) {
      const double sk = static_cast<double>(k) / 29.0;
      const Eigen::Vector3d expected = master[k] + along + (2.0 * sk + 1.0) * (r0 - along);
      EXPECT_NEAR((members.begin(s)[k] - expected).norm(), 0.0, 1e-6);
    }
  }
}

TEST(Members, TwistTurnsAboutTheMaster) {
  OneWisp w;
  MemberOptions options;
  options.lengthSpread = 0;
  options.deviation = {{0.0, 1.0}};
  options.twistDegrees = 90.0;
  const StrandSet members = buildMembers(w.masters, w.regions, w.samples, options);
  const Eigen::Vector3d* master = w.masters.begin(0);
  for (std::size_t s = 0; s < members.strandCount(); ++s) {
    const Eigen::Vector3d r0 = members.begin(s)[0] - master[0];
    const Eigen::Vector3d rEnd = members.begin(s)[29] - master[29];
    EXPECT_NEAR(rEnd.norm(), r0.norm(), 1e-6);
    const Eigen::Vector2d a(r0.x(), r0.z()), b(rEnd.x(), rEnd.z());
    EXPECT_NEAR(std::abs(a.normalized().dot(b.normalized())), 0.0, 0.05);  // a quarter turn
  }
}

// Regression: fig10_straight.json (100 wisps x 100 strands combed down over the face, growth
// step l = 5 mm) had 142 members with a segment over 2 l, the longest 4.7 l: equation (3)'s
// offsets swung round sharp bends of the masters in one node, and members of the wisp beside
// the nose were pushed from deep inside it to its far side and underside. Now the longest is
// about 2.0 l.
/// A member whose root lies behind its master along the scalp follows the master's path round
/// a bend, instead of carrying its offset rigidly and swinging it out of the bend (with the
/// master bending 90 degrees, that put the member 2 cm off its path, above the master).
TEST(Members, FollowTheirMasterRoundABend) {
  const auto head = test::sphereHead();
  const HeadSamples samples{head, Grid::covering(head->scalpBounds(), 0.01, 0.15)};
  // Far above the sphere: forward along +x for 10 segments, then down for 20.
  const Eigen::Vector3d root(0.0, 0.5, 0.0);
  constexpr double kStep = 0.005;
  std::vector<Eigen::Vector3d> m{root};
  for (int k = 1; k <= 10; ++k) m.push_back(root + Eigen::Vector3d(kStep * k, 0, 0));
  for (int k = 1; k <= 20; ++k) m.push_back(m[10] - Eigen::Vector3d(0, kStep * k, 0));
  StrandSet masters;
  masters.add(m, 0, true, StopReason::WeakField);
  WispRegions regions;
  regions.centres = {root};
  regions.centreNormals = {Eigen::Vector3d::UnitY()};
  // One member 4 segments behind its master, one 4 segments ahead.
  regions.memberRoots = {root - Eigen::Vector3d(0.02, 0, 0), root + Eigen::Vector3d(0.02, 0, 0)};
  regions.memberOffsets = {0, 2};
  MemberOptions options;
  options.lengthSpread = 0;
  options.deviation = {{0.0, 1.0}};
  const StrandSet members = buildMembers(masters, regions, samples, options);
  ASSERT_EQ(members.size(0), m.size());
  for (std::size_t k = 0; k < members.size(0); ++k) {
    // Node k is where the master's path is 4 segments before node k (behind the root, on the
    // line it leaves along).
    const double u = static_cast<double>(k) - 4.0;
    const Eigen::Vector3d expected = u <= 0.0 ? Eigen::Vector3d(root + Eigen::Vector3d(kStep * u, 0, 0)) : m[static_cast<std::size_t>(u)];
    EXPECT_NEAR((members.begin(0)[k] - expected).norm(), 0.0, 1e-9) << "node " << k;
  }
  // The one ahead stays on the master's path (the corner of the bend is the only place off
  // the straight legs) and ends at its tip instead of running past it.
  ASSERT_EQ(members.size(1), m.size());
  for (std::size_t k = 0; k < members.size(1); ++k) {
    const Eigen::Vector3d& p = members.begin(1)[k];
    const double offPath = std::min(std::abs(p.y() - root.y()) + std::max(0.0, p.x() - m[10].x()),
                                    std::abs(p.x() - m[10].x()) + std::max(0.0, p.y() - root.y()));
    EXPECT_NEAR(offPath, 0.0, 1e-9) << "node " << k;
  }
  EXPECT_NEAR((members.begin(1)[members.size(1) - 1] - m.back()).norm(), 0.0, 1e-9);
}

/// With its path before curling as the frame guide, a curled master's members are curled as it
/// is: each is the master moved by its offset, which keeps its direction round the curls (the
/// master's own frames turn with the helix and swing the offset round it).
TEST(Members, CurledMastersGuidedByTheirPathBeforeCurlingHaveParallelMembers) {
  const auto head = test::sphereHead();
  const HeadSamples samples{head, Grid::covering(head->scalpBounds(), 0.01, 0.15)};
  const Eigen::Vector3d root(0.0, 0.6, 0.0);  // far above the sphere
  constexpr double kStep = 0.005, kRadius = 0.006;
  constexpr int kNodes = 40, kNodesPerTurn = 8;
  std::vector<Eigen::Vector3d> straight, helix;
  for (int k = 0; k < kNodes; ++k) {
    const double a = 2.0 * std::numbers::pi * k / kNodesPerTurn;
    straight.push_back(root - Eigen::Vector3d(0, kStep * k, 0));
    helix.push_back(straight.back() + kRadius * Eigen::Vector3d(std::cos(a) - 1.0, 0, std::sin(a)));
  }
  StrandSet masters, guides;
  masters.add(helix, 0, true, StopReason::WeakField);
  guides.add(straight, 0, true, StopReason::WeakField);
  WispRegions regions;
  regions.centres = {root};
  regions.centreNormals = {Eigen::Vector3d::UnitY()};
  const Eigen::Vector3d offset(0.0, 0.0, 0.01);
  regions.memberRoots = {root + offset};
  regions.memberOffsets = {0, 1};
  MemberOptions options;
  options.lengthSpread = 0;
  options.deviation = {{0.0, 1.0}};
  const StrandSet guided = buildMembers(masters, regions, samples, options, nullptr, nullptr, &guides);
  ASSERT_EQ(guided.size(0), helix.size());
  for (std::size_t k = 0; k < helix.size(); ++k) {
    EXPECT_NEAR((guided.begin(0)[k] - (helix[k] + offset)).norm(), 0.0, 1e-9) << "node " << k;
  }
  // Unguided, the helix's own frames turn the offset: the member leaves the parallel copy.
  const StrandSet unguided = buildMembers(masters, regions, samples, options);
  double farthest = 0.0;
  for (std::size_t k = 0; k < helix.size(); ++k) {
    farthest = std::max(farthest, (unguided.begin(0)[k] - (helix[k] + offset)).norm());
  }
  EXPECT_GT(farthest, 0.002);
}

/// A member well ahead of a master that leaves the scalp steeply and bends over within a few
/// nodes takes more nodes to reach the master's path (issue 9, item 5): it read the path two
/// segments on per node, its offset along the scalp fading out and the rest of it turning with
/// the nearest node's frame, two nodes at a time, and had a 2.5 l step (3.1 l once a drag
/// stretched that part of the master).
TEST(Members, AMemberAheadOfASteepMasterReachesItsPathInStepsOfUnderTwoSegments) {
  const auto head = test::sphereHead();
  const HeadSamples samples{head, Grid::covering(head->scalpBounds(), 0.01, 0.15)};
  const Eigen::Vector3d root(0.0, 0.5, 0.0);  // far above the sphere
  constexpr double kStep = 0.005;
  std::vector<Eigen::Vector3d> m{root};
  for (int k = 0; k < 30; ++k) {
    const double a =
        std::min(90.0, 25.0 * k) * std::numbers::pi / 180.0;  // up, then over to +z in 4 nodes
    m.push_back(m.back() + kStep * Eigen::Vector3d(0.3, std::cos(a), std::sin(a)).normalized());
  }
  StrandSet masters;
  masters.add(m, 0, true, StopReason::WeakField);
  WispRegions regions;
  regions.centres = {root};
  regions.centreNormals = {Eigen::Vector3d::UnitY()};
  // 1.6 segments ahead along the scalp, 1 cm aside (into the bend's plane).
  regions.memberRoots = {root + Eigen::Vector3d(0.008, 0.0, -0.010)};
  regions.memberOffsets = {0, 1};
  MemberOptions options;
  options.lengthSpread = 0;
  options.deviation = {{0.0, 1.0}};
  const StrandSet members = buildMembers(masters, regions, samples, options);
  ASSERT_EQ(members.size(0), m.size());
  double longest = 0.0;
  for (std::size_t k = 1; k < members.size(0); ++k) longest = std::max(longest, (members.begin(0)[k] - members.begin(0)[k - 1]).norm());
  std::cout << "[ figures  ] longest member segment " << longest / kStep << " l\n";
  EXPECT_LE(longest, 2.0 * kStep);
  EXPECT_EQ(members.begin(0)[0], regions.memberRoots[0]);
}

TEST(Members, SegmentsStayNearTheStepOverTheFace) {
  constexpr double kLongestSegmentSteps = 2.5;
  auto document = readDocument(test::dataPath("styles/fig10_straight.json"));
  ASSERT_TRUE(document.has_value()) << document.error().message;
  Pipeline pipeline;
  const auto result = pipeline.run(*document, test::dataPath("styles"));
  ASSERT_TRUE(result.has_value()) << result.error().message;
  const double l = document->growth.step;
  const StrandSet& members = *result->members;
  ASSERT_EQ(members.strandCount(), 9900u);
  double longest = 0.0;
  std::size_t longestStrand = 0, inside = 0;
  const SpatialIndex& index = result->head->headIndex();
  for (std::size_t s = 0; s < members.strandCount(); ++s) {
    const Eigen::Vector3d* p = members.begin(s);
    ClosestPoint nearest = index.closestPoint(p[0]);
    for (std::size_t k = 1; k < members.size(s); ++k) {
      const double segment = (p[k] - p[k - 1]).norm();
      if (segment > longest) {
        longest = segment;
        longestStrand = s;
      }
      nearest = index.closestPoint(p[k], nearest);  // as head->inside(p[k]), started nearby
      inside += nearest.inside ? 1 : 0;
    }
  }
  EXPECT_LT(longest, kLongestSegmentSteps * l) << "strand " << longestStrand;
  EXPECT_EQ(inside, 0u);
}

// pushDepth and pullRate are not document parameters: out of range they are a bug in the
// caller, caught by HF_ASSERT (issue 10: algorithms assert their preconditions).
TEST(MembersDeathTest, PullOptionsArePreconditions) {
#if !defined(NDEBUG) || defined(HF_ENABLE_ASSERTS)
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  OneWisp w;
  MemberOptions options;
  options.pullRate = 0.0;
  EXPECT_DEATH((void)buildMembers(w.masters, w.regions, w.samples, options),
               "pullRate must be positive");
  options.pullRate = 0.0025;
  options.pushDepth = -0.001;
  EXPECT_DEATH((void)buildMembers(w.masters, w.regions, w.samples, options),
               "pushDepth must not be negative");
#else
  GTEST_SKIP() << "HF_ASSERT is compiled out in this build";
#endif
}

TEST(Members, DeviationFunctionIsPiecewiseLinear) {
  const std::vector<Eigen::Vector2d> knots{{0.0, 1.0}, {0.5, 3.0}, {1.0, 2.0}};
  EXPECT_NEAR(evaluateDeviation(knots, 0.0), 1.0, kTol);
  EXPECT_NEAR(evaluateDeviation(knots, 0.25), 2.0, kTol);
  EXPECT_NEAR(evaluateDeviation(knots, 0.75), 2.5, kTol);
  EXPECT_NEAR(evaluateDeviation(knots, 2.0), 2.0, kTol);
}

TEST(Members, HangDeviationTableOfManyKnotsEvaluatesLikeItsPieces) {
  // A long knot table used to be scanned for every node of every member; bisection gives the
  // same piecewise-linear value.
  std::vector<Eigen::Vector2d> knots;
  for (int i = 0; i <= 10000; ++i) knots.emplace_back(i / 10000.0, (i % 3) * 0.5);
  for (const double s : {0.0, 0.00005, 0.3333, 0.5, 0.77777, 1.0}) {
    const auto i = static_cast<std::size_t>(std::floor(s * 10000.0));
    const std::size_t j = std::min<std::size_t>(i + 1, 10000);
    const double t = i == j ? 0.0 : (s - knots[i].x()) / (knots[j].x() - knots[i].x());
    EXPECT_NEAR(evaluateDeviation(knots, s), (1.0 - t) * knots[i].y() + t * knots[j].y(), 1e-9) << s;
  }
  EXPECT_EQ(evaluateDeviation(knots, -1.0), knots.front().y());
  EXPECT_EQ(evaluateDeviation(knots, 2.0), knots.back().y());
}

}  // namespace
}  // namespace hf
