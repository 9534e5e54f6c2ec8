// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hf/constraints/curve_geometry.h"
#include "hf/geometry/head_samples.h"
#include "hf/progress.h"
#include "hf/strands/members.h"
#include "hf/strands/strand_set.h"
#include "hf/strands/wisp_regions.h"

namespace hf {

// === Frame guides: the paths whose frames members take (buildMembers' `frameGuides`)

/// \brief The frame guides of `masters` (one per wisp): strand w is `before[w]`, the path of
/// master w before curls and drags, when it has at least as many nodes as the master and more
/// than one; otherwise a lone root: the master is its own guide. The one place that says which
/// path guides a master: the curl stage and the edit list (applyEdits) both make theirs here.
StrandSet frameGuides(const StrandSet& masters, const std::vector<std::vector<Eigen::Vector3d>>& before);

/// \brief The paths of `guides` (frameGuides) as `before` for frameGuides: empty for a wisp
/// whose master is its own guide (a lone root, or no guide at all when `guides` is null).
std::vector<std::vector<Eigen::Vector3d>> guidePaths(const StrandSet* guides, const StrandSet& masters);

// === The members stage

/// \brief The members of every wisp (or of the wisps marked in `onlyWisps`), in wisp order:
/// buildMembers about `masters` in the frames of `guides` (frameGuides), then the members of a
/// ponytail's wisps gathered with their masters (gatherPonytailMembers).
/// \throws InvalidInput as buildMembers; hf::Cancelled when `progress` was cancelled.
/// \see Wang 2009, Hair modeling by vector fields, §1.3 (wisps) and §2.1.2 (ponytail)
StrandSet buildWispMembers(const StrandSet& masters, const StrandSet& guides, const WispRegions& regions,
                           const HeadSamples& samples, const std::vector<CurveGeometry>& curves,
                           const MemberOptions& options, ProgressSink* progress = nullptr,
                           const std::vector<bool>* onlyWisps = nullptr);

}  // namespace hf
