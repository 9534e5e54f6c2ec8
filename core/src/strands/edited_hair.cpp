// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/edited_hair.h"

#include <utility>

#include "hf/assert.h"
#include "hf/strands/wisp_members.h"

namespace hf {

EditedHair editHair(const StrandSet& masters, const StrandSet& members, const std::vector<WispEdit>& edits,
                    const EditContext& context, const std::vector<CurveGeometry>& curves,
                    const MemberOptions& memberOptions, ProgressSink* progress) {
  HF_ASSERT(context.samples != nullptr && context.regions != nullptr, "editHair needs the samples and the regions");
  EditedHair out;
  out.edits = applyEdits(masters, edits, context, progress);
  const StrandSet& edited = out.edits.masters;
  // The members rebuilt for regenerated wisps gather at the regenerate edits' ties too.
  std::vector<CurveGeometry> gathering = curves;
  gathering.insert(gathering.end(), out.edits.ponytails.begin(), out.edits.ponytails.end());
  const StrandSet rebuilt = buildWispMembers(edited, out.edits.guides, *context.regions, *context.samples, gathering,
                                             memberOptions, progress, &out.edits.touched);
  out.members = spliceMembers(members, rebuilt, out.edits.touched, edited.strandCount());
  return out;
}

}  // namespace hf
