// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <string>

#include "hf/document/hairstyle_document.h"
#include "hf/expected.h"
#include "hf/pipeline.h"
#include "hf/strands/curve_fidelity.h"

namespace hf {

// === Run report

/// \brief The JSON report of one run, as `hairflow generate --report` writes it and the Python
/// module's `result.report` parses it.
///
/// Keys: `hairflow_report` (format version, 1); `wisps`, `masters`, `members`, `strands` and
/// `nodes` (counts of strands and of their points, masters and members together); `curves` (the
/// document's curves); `grid` with `dims` (node counts along x, y, z), `cell` (metres), `origin`
/// (position of node (0, 0, 0) in head space, metres) and the `constrained`, `reached` (hops ≥ 0)
/// and `blocked` (inside the head) node counts; `stop` with one histogram of stop reasons for
/// `masters` and one for `members`, keyed by `stopReasonName`; `curls`, one object per curl
/// curve (`curve`: its index in the document) and then per applied curl edit (`edit`: its
/// index), each with `fitted` {`amplitude` (A, metres), `frequency` (P, 1/metre)} from the
/// stroke, `wisps` (masters curled), `measured` (of those, long enough for measureCurl) and
/// `realised` {`amplitude`, `frequency`}, the means over the measured masters, or null when
/// none was measured; `edits`, one object per document edit with its `edit` index, `type`,
/// `status` (`applied`, `skipped`, `stale` or `disabled`) and `message`; `field` {`method`: `field.method`}; `laplace`, only under `field.method` "laplace":
/// {`seconds`, `iterations` (conjugate-gradient iterations over x, y and z), `residual` (the
/// largest relative residual of the three), `converged`, `unknowns` (free nodes solved for)};
/// `seconds` per stage, keyed by `stageName`, and their `total`; `curve_fidelity`, one entry per curve (`curveFidelityOf`).
/// \param result a successful `Pipeline::run` result; stages it lacks count as empty.
/// \param document the document that was run (with any overrides applied).
/// \returns pretty-printed JSON text ending in a newline.
std::string formatReport(const PipelineResult& result, const HairstyleDocument& document);

/// \brief How well each of the run's curves was reproduced (hf/strands/curve_fidelity.h),
/// measured on the grown masters with the wisp each curve seeded; empty when the run has no
/// curves or masters.
std::vector<CurveFidelity> curveFidelityOf(const PipelineResult& result);

// === Outputs by extension

/// \brief Writes one output of a run in the format its extension names, atomically: `.vti`
/// writes the field, `.vtp`, `.obj`, `.hair` and `.usda` write every strand (masters, then
/// members, as `PipelineResult::allStrands`).
/// \param result a successful `Pipeline::run` result.
/// \param path the file to write; its extension picks the format (`exportFormatFor`).
/// \returns an error naming the file when its extension is unknown, when `.hair` cannot hold a
///   strand, or when it cannot be written.
Expected<void> writeOutput(const PipelineResult& result, const std::filesystem::path& path);

}  // namespace hf
