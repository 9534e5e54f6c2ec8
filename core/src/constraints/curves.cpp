// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/constraints/curves.h"

#include <utility>

namespace hf {

Expected<std::vector<CurveGeometry>> buildCurves(const std::vector<HairCurve>& curves, const HeadModel& head,
                                                 const FieldSpec& field, const CurveOptions& options) {
  std::vector<CurveGeometry> out;
  out.reserve(curves.size());
  for (std::size_t i = 0; i < curves.size(); ++i) {
    auto geometry = buildCurveGeometry(curves[i], i, head, field, options);
    if (!geometry) return Unexpected{geometry.error()};
    out.push_back(std::move(*geometry));
  }
  return out;
}

}  // namespace hf
