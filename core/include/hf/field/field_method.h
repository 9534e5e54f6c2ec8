// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <optional>

#include "hf/constraints/constraint_set.h"
#include "hf/document/hairstyle_document.h"
#include "hf/field/laplace_field.h"
#include "hf/field/vector_field.h"
#include "hf/geometry/head_samples.h"
#include "hf/progress.h"

namespace hf {

/// \brief The field a document's `field` selects, and how its solve went.
struct MethodField {
  VectorField field;  ///< the field hair grows from
  /// `field.method` "laplace": equation (1)'s field the solve started from (under "propagation"
  /// that is `field` itself).
  std::optional<VectorField> propagated;
  std::optional<LaplaceStats> laplace;  ///< `field.method` "laplace": how the solve went
};

/// \brief The field of `constraints` that `spec.method` selects: equation (1) with `spec.sigma`
/// (solveField), or the harmonic field of the same constraints, solved from the propagated one
/// (solveLaplaceField).
/// \throws hf::Cancelled when `progress` is cancelled.
MethodField solveMethodField(const ConstraintSet& constraints, const HeadSamples& samples, const FieldSpec& spec,
                             ProgressSink* progress = nullptr);

}  // namespace hf
