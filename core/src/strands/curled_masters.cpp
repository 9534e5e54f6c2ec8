// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/curled_masters.h"

#include "hf/strands/wisp_members.h"

namespace hf {

CurledMasters curlMasters(const StrandSet& grown, const VectorField& field, const std::vector<CurveGeometry>& curves,
                          const HeadSamples& samples, const Eigen::Vector3d& upTarget,
                          const CurlMastersOptions& options) {
  CurledMasters out;
  out.owner = curlOwners(field, curves, grown, options.owners);
  std::vector<std::vector<Eigen::Vector3d>> before(grown.strandCount());
  for (std::size_t w = 0; w < grown.strandCount(); ++w) {
    std::vector<Eigen::Vector3d> path(grown.begin(w), grown.begin(w) + grown.size(w));
    if (out.owner[w] >= 0) {
      const CurlFit& fit = curves[static_cast<std::size_t>(out.owner[w])].curl;
      before[w] = resampleForCurl(path, fit.frequency);
      path = curlStrand(before[w], CurlParams{fit.amplitude, fit.frequency}, upTarget);
      for (std::size_t k = 1; k < path.size(); ++k) path[k] = samples.pushOut(path[k], options.clearance);
    }
    out.masters.add(path, grown.wisp[w], true, grown.stop[w]);
  }
  out.guides = frameGuides(out.masters, before);
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const CurveGeometry& curve = curves[k];
    if (curve.type != CurveType::Curl) continue;
    std::vector<std::vector<Eigen::Vector3d>> curled;
    for (std::size_t w = 0; w < out.owner.size(); ++w) {
      if (out.owner[w] == static_cast<std::int32_t>(k)) {
        curled.emplace_back(out.masters.begin(w), out.masters.begin(w) + out.masters.size(w));
      }
    }
    out.curls.push_back({k, summariseCurl(CurlParams{curve.curl.amplitude, curve.curl.frequency}, curled)});
  }
  return out;
}

}  // namespace hf
