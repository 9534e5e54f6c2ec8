// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstddef>

#include "hf/io/strand_export.h"
#include "hf/pipeline.h"
#include "hf/strands/strand_set.h"

namespace hf {

// === Statistics of a run

/// \brief How many strands stopped for each reason, indexed by the `StopReason` code.
using StopTally = std::array<std::size_t, kStopReasonCount>;

/// \brief Node counts of a run's field grid (all zero when the run has no field).
struct FieldStatistics {
  std::array<int, 3> dims{0, 0, 0};  ///< node counts along x, y, z
  double cell = 0.0;                 ///< node spacing, metres (0 without a field)
  std::size_t nodes = 0;             ///< every node of the grid
  std::size_t constrained = 0;       ///< nodes a curve set
  std::size_t reached = 0;           ///< nodes equation (1) reached (hops ≥ 0)
  std::size_t blocked = 0;           ///< nodes inside the head
};

/// \brief The counts a run is summarised by: what the command line's report and summary, the
/// statistics panel and the viewport's stop legend show.
struct RunStatistics {
  /// Wisps: the scalp regions, or the masters when the run has no regions.
  std::size_t wisps = 0;
  std::size_t masters = 0;      ///< master strands (one per wisp)
  std::size_t members = 0;      ///< member strands
  std::size_t strands = 0;      ///< masters and members
  std::size_t masterNodes = 0;  ///< points of the masters
  std::size_t memberNodes = 0;  ///< points of the members
  std::size_t nodes = 0;        ///< points of every strand
  std::size_t curves = 0;       ///< the run's curves
  FieldStatistics field;
  StopTally masterStops{};  ///< why the masters stopped
  StopTally memberStops{};  ///< why the members stopped
  StopTally stops{};        ///< why every strand stopped (the two tallies summed)
  /// What the strand files hold: strands that stopped at their root are left out of them.
  ExportCounts exported;
};

/// \brief Counts strands, nodes, stop reasons and field nodes of `result`; stages it lacks
/// count as empty. Linear in the strand points and the grid nodes.
/// \param result a `Pipeline::run` result, or part of one.
RunStatistics statisticsOf(const PipelineResult& result);

/// \brief Why each strand of `strands` stopped.
StopTally stopTally(const StrandSet& strands);

}  // namespace hf
