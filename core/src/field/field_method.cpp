// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/field/field_method.h"

#include <utility>

namespace hf {

MethodField solveMethodField(const ConstraintSet& constraints, const HeadSamples& samples, const FieldSpec& spec,
                             ProgressSink* progress) {
  MethodField out;
  out.field = solveField(constraints, samples, FieldOptions{spec.sigma}, progress);
  if (spec.method == FieldMethod::Laplace) {
    LaplaceField harmonic = solveLaplaceField(out.field, {}, progress);
    out.propagated = std::move(out.field);
    out.field = std::move(harmonic.field);
    out.laplace = harmonic.stats;
  }
  return out;
}

}  // namespace hf
