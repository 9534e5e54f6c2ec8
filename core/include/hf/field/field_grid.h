// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "hf/constraints/curve_geometry.h"
#include "hf/document/hairstyle_document.h"
#include "hf/expected.h"
#include "hf/geometry/grid.h"

namespace hf {

// === The grid of the field (the samples stage samples the head over it)

/// \brief Checks that the grid over the scalp's box alone fits in kMaxGridNodes at `spec`,
/// before the curves are built, so that its keys are blamed before any curve.
/// \returns BadParameter naming `grid.padding` when the scalp's box alone would fit at this
///   cell, else `grid.cell`.
Expected<void> checkScalpGrid(const Box3& scalp, const GridSpec& spec);

/// \brief The grid of the field: over `covered` (fieldGridBox of the scalp and the curves) at
/// `spec.cell`, padded by `spec.padding`.
/// \returns BadDocument naming the curve that makes the grid too big ("curves[3]: reaches
///   2.1 m below the scalp; the grid at cell 5 mm would need 1.2e+09 nodes (limit 8388608): ...").
Expected<Grid> fieldGrid(const Box3& scalp, const Box3& covered, const std::vector<CurveGeometry>& curves,
                         const GridSpec& spec);

}  // namespace hf
