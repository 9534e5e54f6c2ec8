// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "hf/constraints/curve_geometry.h"
#include "hf/progress.h"
#include "hf/strands/edits.h"
#include "hf/strands/members.h"
#include "hf/strands/strand_set.h"

namespace hf {

// === The edits stage

/// \brief The hair after the edit list.
struct EditedHair {
  EditResult edits;   ///< the edited masters, which wisps the edits touched, one report per edit
  StrandSet members;  ///< members of every wisp, in wisp order
};

/// \brief Replays `edits` on `masters` (applyEdits) and rebuilds the members of the wisps they
/// touched (buildWispMembers in the edited frame guides); the members of the other wisps are
/// taken from `members` (spliceMembers), so the result equals a full rebuild.
/// \pre `context.samples` and `context.regions` are set; `members` are those of `masters`.
/// \throws hf::Cancelled when `progress` was cancelled; InvalidInput as buildMembers.
/// \see Wang 2009, Hair modeling by vector fields, §2.2
EditedHair editHair(const StrandSet& masters, const StrandSet& members, const std::vector<WispEdit>& edits,
                    const EditContext& context, const std::vector<CurveGeometry>& curves,
                    const MemberOptions& memberOptions, ProgressSink* progress = nullptr);

}  // namespace hf
