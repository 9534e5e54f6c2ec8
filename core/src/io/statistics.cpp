// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/io/statistics.h"

namespace hf {
namespace {

FieldStatistics fieldStatistics(const VectorField& field) {
  FieldStatistics out;
  out.dims = field.grid.dims;
  out.cell = field.grid.cell;
  out.nodes = field.hops.size();
  for (std::size_t i = 0; i < field.hops.size(); ++i) {
    out.constrained += field.constrained[i];
    out.reached += field.hops[i] >= 0 ? 1 : 0;
    out.blocked += field.hops[i] == VectorField::kBlocked ? 1 : 0;
  }
  return out;
}

void addExported(ExportCounts& total, const StrandSet& strands) {
  const ExportCounts c = exportedCounts(strands);
  total.strands += c.strands;
  total.points += c.points;
  total.rootOnly += c.rootOnly;
}

}  // namespace

StopTally stopTally(const StrandSet& strands) {
  StopTally tally{};
  for (const StopReason s : strands.stop) {
    const auto code = static_cast<std::size_t>(s);
    if (code < tally.size()) ++tally[code];
  }
  return tally;
}

RunStatistics statisticsOf(const PipelineResult& result) {
  RunStatistics s;
  if (result.masters) {
    s.masters = result.masters->strandCount();
    s.masterNodes = result.masters->pointCount();
    s.masterStops = stopTally(*result.masters);
    addExported(s.exported, *result.masters);
  }
  if (result.members) {
    s.members = result.members->strandCount();
    s.memberNodes = result.members->pointCount();
    s.memberStops = stopTally(*result.members);
    addExported(s.exported, *result.members);
  }
  s.strands = s.masters + s.members;
  s.nodes = s.masterNodes + s.memberNodes;
  for (std::size_t k = 0; k < s.stops.size(); ++k) s.stops[k] = s.masterStops[k] + s.memberStops[k];
  s.wisps = result.regions ? result.regions->centres.size() : s.masters;
  s.curves = result.curves ? result.curves->size() : 0;
  if (result.field) s.field = fieldStatistics(*result.field);
  return s;
}

}  // namespace hf
