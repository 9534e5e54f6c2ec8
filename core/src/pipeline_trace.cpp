// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/pipeline_trace.h"

#include <algorithm>
#include <string>

#include "hf/assert.h"

namespace hf {

Expected<WispTrace> traceWisp(const PipelineResult& result, std::size_t wisp) {
  HF_ASSERT(result.field && result.samples && result.regions && result.grownMasters,
            "traceWisp: the result of a finished run");
  const std::size_t count = result.regions->centres.size();
  if (wisp >= count) {
    return makeError(ErrorCode::BadParameter,
                     "wisp " + std::to_string(wisp) + ": the hairstyle has " + std::to_string(count) +
                         (count == 1 ? " wisp (0)" : " wisps (0 to " + std::to_string(count - 1) + ")"));
  }
  WispTrace out;
  out.wisp = wisp;
  out.trace = traceGrowth(*result.field, *result.samples, result.regions->centres[wisp], result.grow);
  const StrandSet& masters = *result.grownMasters;
  const std::vector<Eigen::Vector3d> points = out.trace.points();
  out.gathered = wisp >= masters.strandCount() || masters.size(wisp) != points.size() ||
                 !std::equal(points.begin(), points.end(), masters.begin(wisp));
  return out;
}

}  // namespace hf
