// SPDX-License-Identifier: GPL-3.0-or-later
// Which hair a curl curve curls (issue 9, item 1): the hair that flows along it.
#include "hf/strands/curl_owner.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "hf/pipeline.h"
#include "support/builders.h"

namespace hf {
namespace {

/// Distance of `q` from a polyline.
double distanceFrom(const Eigen::Vector3d& q, const std::vector<Eigen::Vector3d>& line) {
  double best = 1e9;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Eigen::Vector3d a = line[i], d = line[i + 1] - a;
    const double t = std::clamp((q - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (q - (a + t * d)).norm());
  }
  return best;
}

/// The share of a strand's length (by segment midpoints) within `near` of a polyline.
double shareNear(const StrandSet& set, std::size_t s, const std::vector<Eigen::Vector3d>& line, double near) {
  double length = 0.0, within = 0.0;
  const Eigen::Vector3d* p = set.begin(s);
  for (std::size_t k = 1; k < set.size(s); ++k) {
    const double segment = (p[k] - p[k - 1]).norm();
    length += segment;
    within += distanceFrom(0.5 * (p[k] + p[k - 1]), line) < near ? segment : 0.0;
  }
  return length > 0.0 ? within / length : 0.0;
}

struct Census {
  std::size_t curled = 0, along = 0, curledAlong = 0, wisps = 0;
};

/// Counts the curled masters and those whose grown path runs along `centre`: within `near` of
/// it over more than half its length, the rule's "follows the curl over most of its length"
/// measured on the geometry rather than on the field's grid labels. `near` is one region
/// diameter (sqrt(scalp area / K), 3 cm at K = 100): the wisp beside the curl's own wisp that
/// runs parallel to it, and hair that joins the curl's flow from a root further up and runs
/// along it to its end, follow the curl; hair a wisp further away does not.
Census census(const PipelineResult& r, std::size_t curlIndex, const std::vector<Eigen::Vector3d>& centre,
              double near = 0.03) {
  Census c;
  c.wisps = r.grownMasters->strandCount();
  for (std::size_t w = 0; w < c.wisps; ++w) {
    const bool curled = (*r.curlOwner)[w] == static_cast<std::int32_t>(curlIndex);
    const bool along = r.grownMasters->size(w) > 4 && shareNear(*r.grownMasters, w, centre, near) > 0.5;
    c.curled += curled ? 1 : 0;
    c.along += along ? 1 : 0;
    c.curledAlong += curled && along ? 1 : 0;
  }
  return c;
}

/// The master rooted at curve `curve` (item 3) is curled by it and stays within 5 mm (mean) of
/// its centre curve.
void expectOwnWispCurled(const PipelineResult& r, std::size_t curve) {
  ASSERT_LT(curve, r.regions->curveWisp.size());
  const std::int32_t own = r.regions->curveWisp[curve];
  ASSERT_GE(own, 0);
  const auto w = static_cast<std::size_t>(own);
  EXPECT_EQ((*r.curlOwner)[w], static_cast<std::int32_t>(curve)) << "wisp " << w;
  double sum = 0.0;
  for (std::size_t k = 0; k < r.grownMasters->size(w); ++k) sum += distanceFrom(r.grownMasters->begin(w)[k], r.curves->at(curve).points);
  EXPECT_LT(sum / static_cast<double>(r.grownMasters->size(w)), 0.005) << "wisp " << w;
}

TEST(CurlOwner, PonytailAndCurlBehindTheEarCurlsOnlyTheHairAlongTheCurl) {
  const auto head = test::mannequinHeadModel();
  const HairCurve curl = test::wavyCurve(test::fallingCurve(*head, 60, 20, 0.14), 0.006, 0.036);
  Pipeline pipeline;
  const auto r = pipeline.run(test::documentWith({test::backPonytail(*head), curl}, 100, 2), ".");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  const Census c = census(*r, 1, r->curves->at(1).points);
  expectOwnWispCurled(*r, 1);
  // Before: the rule "nearest root" curled all 100 masters, the ponytail's too.
  EXPECT_LT(c.curled, c.wisps / 5) << c.curled << " of " << c.wisps << " curled";
  EXPECT_GE(c.curled, 1u);
  EXPECT_EQ(c.curledAlong, c.curled) << "every curled master runs along the curl";
  // The ponytail's hair (through the tie) is not curled.
  const Eigen::Vector3d O = r->curves->at(0).tiePoint;
  std::size_t ponytailCurled = 0, ponytail = 0;
  for (std::size_t w = 0; w < c.wisps; ++w) {
    double nearest = 1e9;
    for (std::size_t k = 0; k < r->grownMasters->size(w); ++k) nearest = std::min(nearest, (r->grownMasters->begin(w)[k] - O).norm());
    if (nearest > 0.02) continue;
    ++ponytail;
    ponytailCurled += (*r->curlOwner)[w] >= 0 ? 1 : 0;
  }
  EXPECT_GT(ponytail, c.wisps / 2);
  EXPECT_EQ(ponytailCurled, 0u);
}

TEST(CurlOwner, StraightCurvesAndACurlKeepTheCurlLocal) {
  const auto head = test::mannequinHeadModel();
  const HairCurve curl = test::wavyCurve(test::fallingCurve(*head, 0, 30, 0.16), 0.006, 0.036);
  Pipeline pipeline;
  const auto r = pipeline.run(
      test::documentWith({test::fallingCurve(*head, 90), test::fallingCurve(*head, -90), curl,
                          test::fallingCurve(*head, 150), test::fallingCurve(*head, -150)},
                         100, 2),
      ".");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  const Census c = census(*r, 2, r->curves->at(2).points);
  expectOwnWispCurled(*r, 2);
  EXPECT_GE(c.curled, 1u);
  EXPECT_LT(c.curled, c.wisps / 4) << c.curled << " of " << c.wisps << " curled";
  EXPECT_EQ(c.curledAlong, c.curled) << "every curled master runs along the curl";
}

TEST(CurlOwner, ACurlAloneCurlsOnlyTheHairFollowingIt) {
  const auto head = test::mannequinHeadModel();
  const HairCurve curl = test::wavyCurve(test::fallingCurve(*head, 0, 30, 0.16), 0.006, 0.036);
  Pipeline pipeline;
  const auto r = pipeline.run(test::documentWith({curl}, 100, 2), ".");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  const Census c = census(*r, 0, r->curves->at(0).points);
  expectOwnWispCurled(*r, 0);
  // Before: all 100 curled.
  EXPECT_GE(c.curled, 1u);
  EXPECT_LT(c.curled, c.wisps / 2) << c.curled << " of " << c.wisps << " curled";
  EXPECT_EQ(c.curledAlong, c.curled) << "every curled master runs along the curl";
  // Curling drops no hair over the face: no curled master node is further in front (+z) of
  // the scalp centroid than its grown path was, by more than twice the amplitude.
  const double A = r->curves->front().curl.amplitude;
  for (std::size_t w = 0; w < c.wisps; ++w) {
    if ((*r->curlOwner)[w] < 0) {
      ASSERT_EQ(r->masters->size(w), r->grownMasters->size(w));
      for (std::size_t k = 0; k < r->masters->size(w); ++k) EXPECT_EQ(r->masters->begin(w)[k], r->grownMasters->begin(w)[k]);
      continue;
    }
    double grownFront = -1e9, curledFront = -1e9;
    for (std::size_t k = 0; k < r->grownMasters->size(w); ++k) grownFront = std::max(grownFront, r->grownMasters->begin(w)[k].z());
    for (std::size_t k = 0; k < r->masters->size(w); ++k) curledFront = std::max(curledFront, r->masters->begin(w)[k].z());
    EXPECT_LE(curledFront, grownFront + 2.0 * A + 1e-3) << "wisp " << w;
  }
}

}  // namespace
}  // namespace hf
