// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "hf/constraints/curve_geometry.h"
#include "hf/document/hairstyle_document.h"
#include "hf/expected.h"
#include "hf/geometry/head_model.h"

namespace hf {

// === The curves stage

/// \brief The curves of a document (or of a regenerate edit) as head-space geometry:
/// buildCurveGeometry of each, in order, so `curves[i]` is the geometry of curve i.
/// \param field read for a ponytail's tie point (`tieOffset`).
/// \returns the error of the first curve that does not build, naming it ("curves[2]: ...");
///   an empty list for no curves.
/// \see Wang 2009, Hair modeling by vector fields, §2.1
Expected<std::vector<CurveGeometry>> buildCurves(const std::vector<HairCurve>& curves, const HeadModel& head,
                                                 const FieldSpec& field, const CurveOptions& options = {});

}  // namespace hf
