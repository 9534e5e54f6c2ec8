// SPDX-License-Identifier: GPL-3.0-or-later
// The stage functions on their own: composed by hand they give the pipeline's result.
#include <gtest/gtest.h>

#include <cstring>

#include "hf/constraints/curves.h"
#include "hf/exception.h"
#include "hf/field/field_grid.h"
#include "hf/pipeline.h"
#include "hf/strands/curled_masters.h"
#include "hf/strands/edited_hair.h"
#include "hf/strands/masters.h"
#include "hf/strands/wisp_members.h"
#include "support/builders.h"

namespace hf {
namespace {

bool sameStrands(const StrandSet& a, const StrandSet& b) {
  auto same = [](const auto& x, const auto& y) {
    return x.size() == y.size() && (x.empty() || std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0])) == 0);
  };
  return same(a.points, b.points) && same(a.offsets, b.offsets) && same(a.wisp, b.wisp) && same(a.master, b.master) &&
         same(a.stop, b.stop);
}

HairstyleDocument curlDocument() {
  const auto head = test::mannequinHeadModel();
  HairstyleDocument doc = test::documentWith(
      {test::fallingCurve(*head, 90), test::wavyCurve(test::fallingCurve(*head, 0, 30, 0.16), 0.006, 0.036)}, 12, 4);
  doc.grid.cell = 0.012;
  return doc;
}

TEST(PipelineStages, ComposedByHandTheyGiveThePipelinesResult) {
  const HairstyleDocument doc = curlDocument();
  Pipeline pipeline;
  const auto r = pipeline.run(doc, ".");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  const StrandSet grown = growWispMasters(*r->field, *r->samples, *r->regions, *r->curves, r->grow);
  EXPECT_TRUE(sameStrands(grown, *r->grownMasters));
  const CurledMasters curled = curlMasters(grown, *r->field, *r->curves, *r->samples, r->head->scalpCentroid());
  EXPECT_TRUE(sameStrands(curled.masters, *r->masters));
  EXPECT_EQ(curled.owner, *r->curlOwner);
  ASSERT_EQ(curled.curls.size(), 1u);  // one curl curve
  EXPECT_EQ(curled.curls[0].curve, 1u);
  MemberOptions members;
  members.lengthSpread = doc.wisps.lengthSpread;
  members.deviation = doc.wisps.deviation;
  members.twistDegrees = doc.wisps.twist;
  members.seed = doc.seed;
  const StrandSet built =
      buildWispMembers(curled.masters, curled.guides, *r->regions, *r->samples, *r->curves, members);
  EXPECT_TRUE(sameStrands(built, *r->members));
  // With no edits, editHair changes nothing.
  EditContext context = r->editContext();
  context.guides = &curled.guides;
  const EditedHair same = editHair(curled.masters, built, {}, context, *r->curves, members);
  EXPECT_TRUE(sameStrands(same.edits.masters, curled.masters));
  EXPECT_TRUE(sameStrands(same.members, built));
}

TEST(PipelineStages, BuildCurvesNamesTheFirstCurveThatFails) {
  const auto head = test::mannequinHeadModel();
  EXPECT_TRUE(buildCurves({}, *head, FieldSpec{})->empty());
  HairCurve away;
  away.stroke = Stroke{test::sideCamera(), {{5.0, 5.0}, {40.0, 40.0}}};  // no scalp under the corner
  const auto built = buildCurves({test::fallingCurve(*head, 0), away, away}, *head, FieldSpec{});
  ASSERT_FALSE(built.has_value());
  EXPECT_EQ(built.error().message.rfind("curves[1]", 0), 0u) << built.error().message;
  const auto two = buildCurves({test::fallingCurve(*head, 0), test::fallingCurve(*head, 90)}, *head, FieldSpec{});
  ASSERT_TRUE(two.has_value());
  EXPECT_EQ(two->size(), 2u);
}

TEST(PipelineStages, TheScalpGridBlamesTheCellOrThePadding) {
  const auto head = test::mannequinHeadModel();
  EXPECT_TRUE(checkScalpGrid(head->scalpBounds(), GridSpec{}).has_value());
  const auto cell = checkScalpGrid(head->scalpBounds(), GridSpec{0.0002, 0.0});
  ASSERT_FALSE(cell.has_value());
  EXPECT_EQ(cell.error().message.rfind("grid.cell: ", 0), 0u) << cell.error().message;
  const auto padding = checkScalpGrid(head->scalpBounds(), GridSpec{0.008, 100.0});
  ASSERT_FALSE(padding.has_value());
  EXPECT_EQ(padding.error().message.rfind("grid.padding: ", 0), 0u) << padding.error().message;
  const auto grid = fieldGrid(head->scalpBounds(), head->scalpBounds(), {}, GridSpec{});
  ASSERT_TRUE(grid.has_value());
  EXPECT_GT(grid->nodeCount(), 0);
}

TEST(PipelineStages, FrameGuidesKeepPathsNodeForNodeAndOtherwiseALoneRoot) {
  StrandSet masters;
  masters.add({{0, 0, 0}, {0, -1, 0}, {0, -2, 0}}, 0, true, StopReason::MaxNodes);
  masters.add({{1, 0, 0}, {1, -1, 0}}, 1, true, StopReason::MaxNodes);
  masters.add({{2, 0, 0}, {2, -1, 0}}, 2, true, StopReason::MaxNodes);
  const std::vector<std::vector<Eigen::Vector3d>> before = {
      {{0, 0, 0}, {0.1, -1, 0}, {0.2, -2, 0}}, {{1, 0, 0}}, {}};
  const StrandSet guides = frameGuides(masters, before);
  ASSERT_EQ(guides.strandCount(), 3u);
  EXPECT_EQ(guides.size(0), 3u);
  EXPECT_EQ(guides.begin(0)[2], Eigen::Vector3d(0.2, -2, 0));
  EXPECT_EQ(guides.size(1), 1u);  // shorter than its master: the master guides itself
  EXPECT_EQ(guides.size(2), 1u);
  EXPECT_EQ(guides.begin(2)[0], masters.begin(2)[0]);
  const auto paths = guidePaths(&guides, masters);
  ASSERT_EQ(paths.size(), 3u);
  EXPECT_EQ(paths[0], before[0]);
  EXPECT_TRUE(paths[1].empty() && paths[2].empty());
  for (const auto& path : guidePaths(nullptr, masters)) EXPECT_TRUE(path.empty());
}

TEST(PipelineStages, ACancelledRegenerateEditThrowsCancelled) {
  const auto head = test::mannequinHeadModel();
  const HairstyleDocument doc = curlDocument();
  Pipeline pipeline;
  const auto r = pipeline.run(doc, ".");
  ASSERT_TRUE(r.has_value());
  WispEdit regenerate;
  regenerate.type = EditType::Regenerate;
  regenerate.wisps = {2};
  regenerate.curves = {test::fallingCurve(*head, 45, 20, 0.1)};
  EditContext context = r->editContext();
  ProgressSink cancelled;
  cancelled.cancel();
  EXPECT_THROW((void)applyEdits(*r->masters, {regenerate}, context, &cancelled), Cancelled);
  const EditResult done = applyEdits(*r->masters, {regenerate}, context);
  ASSERT_TRUE(done.reports.at(0).applied) << done.reports.at(0).message;
  EXPECT_TRUE(done.touched.at(2));
}

}  // namespace
}  // namespace hf
