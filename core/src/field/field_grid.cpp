// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/field/field_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "hf/document/size_budget.h"
#include "hf/exception.h"

namespace hf {
namespace {

/// The key to blame when the grid is refused: the padding when the scalp's box alone would fit
/// at this cell, else the cell.
std::string gridKeyAtFault(const Box3& scalp, const GridSpec& spec) {
  try {
    (void)Grid::covering(scalp, spec.cell, 0.0, kMaxGridNodes);
  } catch (const InvalidInput&) {
    return "grid.cell";
  }
  return "grid.padding";
}

/// One line naming the curve that makes the grid over `covered` too big.
std::string curveReachMessage(const Box3& scalp, const Box3& covered, const std::vector<CurveGeometry>& curves,
                              const GridSpec& spec) {
  const CurveReach reach = farthestCurveReach(scalp, curves, spec.padding);
  double nodes = 1.0;
  for (int a = 0; a < 3; ++a) nodes *= std::max(2.0, std::ceil((covered.size()[a] + 2.0 * spec.padding) / spec.cell) + 1.0);
  char text[256];
  std::snprintf(text, sizeof text,
                "curves[%lld]: reaches %.2g m %s the scalp; the grid at cell %.3g mm would need %.3g nodes (limit %lld):"
                " shorten the curve or use a larger grid.cell",
                static_cast<long long>(reach.curve), reach.distance, reach.direction, spec.cell * 1000.0, nodes,
                static_cast<long long>(kMaxGridNodes));
  return text;
}

}  // namespace

Expected<void> checkScalpGrid(const Box3& scalp, const GridSpec& spec) {
  try {
    (void)Grid::covering(scalp, spec.cell, spec.padding, kMaxGridNodes);
  } catch (const InvalidInput& e) {
    const std::string key = gridKeyAtFault(scalp, spec);
    return makeError(ErrorCode::BadParameter, key + ": " + e.what() +
                                                  (key == "grid.cell" ? ": use a larger cell" : ": use a smaller padding"));
  }
  return {};
}

Expected<Grid> fieldGrid(const Box3& scalp, const Box3& covered, const std::vector<CurveGeometry>& curves,
                         const GridSpec& spec) {
  try {
    return Grid::covering(covered, spec.cell, spec.padding, kMaxGridNodes);
  } catch (const InvalidInput&) {
    return makeError(ErrorCode::BadDocument, curveReachMessage(scalp, covered, curves, spec));
  }
}

}  // namespace hf
