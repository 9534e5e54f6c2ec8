// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/wisp_members.h"

#include "hf/strands/ponytail.h"

namespace hf {

StrandSet frameGuides(const StrandSet& masters, const std::vector<std::vector<Eigen::Vector3d>>& before) {
  StrandSet guides;
  for (std::size_t w = 0; w < masters.strandCount(); ++w) {
    const bool guided = w < before.size() && before[w].size() >= masters.size(w) && before[w].size() > 1;
    guides.add(guided ? before[w] : std::vector<Eigen::Vector3d>{masters.begin(w)[0]}, masters.wisp[w], true,
               masters.stop[w]);
  }
  return guides;
}

std::vector<std::vector<Eigen::Vector3d>> guidePaths(const StrandSet* guides, const StrandSet& masters) {
  std::vector<std::vector<Eigen::Vector3d>> paths(masters.strandCount());
  if (guides == nullptr) return paths;
  for (std::size_t w = 0; w < paths.size() && w < guides->strandCount(); ++w) {
    if (guides->size(w) >= masters.size(w) && guides->size(w) > 1) {
      paths[w].assign(guides->begin(w), guides->begin(w) + guides->size(w));
    }
  }
  return paths;
}

StrandSet buildWispMembers(const StrandSet& masters, const StrandSet& guides, const WispRegions& regions,
                           const HeadSamples& samples, const std::vector<CurveGeometry>& curves,
                           const MemberOptions& options, ProgressSink* progress, const std::vector<bool>* onlyWisps) {
  return gatherPonytailMembers(buildMembers(masters, regions, samples, options, progress, onlyWisps, &guides),
                               masters, curves, samples);
}

}  // namespace hf
