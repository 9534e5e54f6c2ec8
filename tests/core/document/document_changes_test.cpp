// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/document/document_changes.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace hf {
namespace {

namespace fs = std::filesystem;

HairCurve curveAt(double x) {
  HairCurve curve;
  curve.points = {{x, 0.3, 0.0}, {x, 0.2, 0.1}};
  return curve;
}

WispEdit editOf(EditType type, std::int32_t wisp) {
  WispEdit edit;
  edit.type = type;
  edit.wisps = {wisp};
  return edit;
}

TEST(DocumentChanges, CurvesAreAddedAtTheEndAndRemovedByIndex) {
  HairstyleDocument d;
  d = withCurveAdded(d, curveAt(0.0));
  d = withCurveAdded(d, curveAt(0.1));
  d = withCurveAdded(d, curveAt(0.2));
  ASSERT_EQ(d.curves.size(), 3U);
  EXPECT_EQ(d.curves[2], curveAt(0.2));
  const HairstyleDocument removed = withCurveRemoved(d, 1);
  ASSERT_EQ(removed.curves.size(), 2U);
  EXPECT_EQ(removed.curves[0], curveAt(0.0));
  EXPECT_EQ(removed.curves[1], curveAt(0.2));
  // Out of range: unchanged (no precondition).
  EXPECT_EQ(withCurveRemoved(d, 3), d);
}

TEST(DocumentChanges, EditsAreAddedRemovedMovedAndToggled) {
  HairstyleDocument d;
  d = withEditAdded(d, editOf(EditType::Cut, 0));
  d = withEditAdded(d, editOf(EditType::Curl, 1));
  d = withEditAdded(d, editOf(EditType::Drag, 2));
  const HairstyleDocument moved = withEditMoved(d, 0, 2);
  ASSERT_EQ(moved.edits.size(), 3U);
  EXPECT_EQ(moved.edits[0].type, EditType::Curl);
  EXPECT_EQ(moved.edits[1].type, EditType::Drag);
  EXPECT_EQ(moved.edits[2].type, EditType::Cut);
  EXPECT_EQ(withEditMoved(moved, 2, 0), d);
  EXPECT_EQ(withEditMoved(d, 0, 3), d);
  EXPECT_EQ(withEditMoved(d, 1, 1), d);
  const HairstyleDocument removed = withEditRemoved(d, 1);
  ASSERT_EQ(removed.edits.size(), 2U);
  EXPECT_EQ(removed.edits[1].type, EditType::Drag);
  EXPECT_EQ(withEditRemoved(d, 5), d);
  const HairstyleDocument disabled = withEditEnabled(d, 2, false);
  EXPECT_FALSE(disabled.edits[2].enabled);
  EXPECT_TRUE(disabled.edits[1].enabled);
  EXPECT_EQ(withEditEnabled(disabled, 2, true), d);
  EXPECT_EQ(withEditEnabled(d, 7, false), d);
}

TEST(DocumentChanges, HeadIsNamedFromTheBaseFolderAndResetsScaleAndScalp) {
  HairstyleDocument d;
  d.head.scale = 0.001;
  d.head.scalp.mesh = "scalp.obj";
  const HairstyleDocument relative = withHead(d, "/data/heads/lps.obj", "/data/styles");
  EXPECT_EQ(relative.head.mesh, "../heads/lps.obj");
  EXPECT_EQ(relative.head.scale, 1.0);
  EXPECT_TRUE(relative.head.scalp.mesh.empty());
  EXPECT_EQ(withHead(d, "/data/heads/./lps.obj", "").head.mesh, "/data/heads/lps.obj");
}

TEST(DocumentChanges, RebasedMeshPathsNameTheSameFiles) {
  DocumentState state;
  state.baseDir = "/data/styles";
  state.document.head.mesh = "../heads/lps.obj";
  state.document.head.scalp.mesh = "/abs/scalp.obj";
  const DocumentState moved = rebased(state, "/data");
  EXPECT_EQ(moved.baseDir, fs::path("/data"));
  EXPECT_EQ(moved.document.head.mesh, "heads/lps.obj");
  EXPECT_EQ(moved.document.head.scalp.mesh, "/abs/scalp.obj");  // absolute: kept
  EXPECT_EQ(rebased(moved, "/data/styles"), state);
  EXPECT_EQ(rebased(state, state.baseDir), state);
  DocumentState builtIn;  // empty paths stay empty
  EXPECT_EQ(rebased(builtIn, "/elsewhere").document.head.mesh, "");
}

TEST(DocumentChanges, ChangedParameterNamesTheOneKeyThatChanged) {
  const HairstyleDocument before;
  for (const ParameterSection& section : kParameterSections) {
    for (const Parameter* p : section.parameters) {
      HairstyleDocument after = before;
      const ParameterValue value = parameterValue(after, *p);
      if (auto* const* number = std::get_if<double*>(&value)) **number += 0.5;
      if (auto* const* integer = std::get_if<int*>(&value)) **integer += 1;
      if (auto* const* seed = std::get_if<std::uint64_t*>(&value)) **seed += 1;
      if (auto* const* text = std::get_if<std::string*>(&value)) **text = "x.obj";
      if (auto* const* sampling = std::get_if<Sampling*>(&value)) **sampling = Sampling::Trilinear;
      if (auto* const* method = std::get_if<FieldMethod*>(&value)) **method = FieldMethod::Laplace;
      if (auto* const* knots = std::get_if<std::vector<Eigen::Vector2d>*>(&value)) (*knots)->back().y() = 5.0;
      EXPECT_EQ(changedParameter(before, after), std::string(p->key));
    }
  }
  EXPECT_EQ(changedParameter(before, before), std::nullopt);
  HairstyleDocument two = before;
  two.grid.cell = 0.01;
  two.seed = 9;
  EXPECT_EQ(changedParameter(before, two), std::nullopt);
  HairstyleDocument curve = withCurveAdded(before, curveAt(0.0));
  EXPECT_EQ(changedParameter(before, curve), std::nullopt);
  curve.grid.cell = 0.01;
  EXPECT_EQ(changedParameter(before, curve), std::nullopt);  // curves are not parameters
}

}  // namespace
}  // namespace hf
