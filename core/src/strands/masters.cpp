// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/masters.h"

#include "hf/strands/ponytail.h"

namespace hf {

StrandSet growWispMasters(const VectorField& field, const HeadSamples& samples, const WispRegions& regions,
                          const std::vector<CurveGeometry>& curves, const GrowOptions& options,
                          ProgressSink* progress) {
  std::vector<std::int32_t> wispIds(regions.centres.size());
  for (std::size_t w = 0; w < wispIds.size(); ++w) wispIds[w] = static_cast<std::int32_t>(w);
  return gatherPonytailMasters(growMasters(field, samples, regions.centres, wispIds, options, progress), curves,
                               samples);
}

}  // namespace hf
