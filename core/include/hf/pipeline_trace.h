// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>

#include "hf/expected.h"
#include "hf/pipeline.h"
#include "hf/strands/growth_trace.h"

namespace hf {

// === Tracing a wisp's master of a run

/// \brief The trace of one wisp's master and how it relates to the run's masters.
struct WispTrace {
  std::size_t wisp = 0;
  GrowthTrace trace;  ///< from the wisp's root (its region's centre) with the run's growth options
  /// Whether the ponytail stage then moved this master (gatherPonytailMasters): its trace is the
  /// master growMasters grew, and PipelineResult::grownMasters holds the gathered one. False for
  /// every wisp of a style with no ponytail, where the trace's points are grownMasters' nodes.
  bool gathered = false;
};

/// \brief Traces wisp `wisp`'s master of `result` as the masters stage grew it: from
/// `result.regions->centres[wisp]` with `result.grow` (traceGrowth).
/// \returns an error naming the wisp and the valid range when `wisp` is not a wisp of the run.
/// \pre `result` is a finished run (field, samples, regions and grownMasters set; HF_ASSERT).
/// \see Wang 2009, Sketch-Based Interactive Hairstyling, §1.2.
Expected<WispTrace> traceWisp(const PipelineResult& result, std::size_t wisp);

}  // namespace hf
