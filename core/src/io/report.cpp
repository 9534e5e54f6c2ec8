// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/io/report.h"

#include <array>
#include <cstddef>
#include <nlohmann/json.hpp>

#include "hf/io/statistics.h"
#include "hf/io/strand_export.h"
#include "hf/strands/curve_fidelity.h"

namespace hf {

namespace {

using Json = nlohmann::ordered_json;

/// A stop-reason tally keyed by name in code order.
Json stopHistogram(const StopTally& counts) {
  Json out = Json::object();
  for (int i = 0; i < kStopReasonCount; ++i) {
    out[stopReasonName(static_cast<StopReason>(i))] = counts[static_cast<std::size_t>(i)];
  }
  return out;
}

/// Fitted and realised A (metres) and P (1/metre) of a curl; `realised` is null when no
/// curled master was long enough to measure.
Json curlFigures(const CurlSummary& s) {
  Json out = Json::object();
  out["fitted"] = {{"amplitude", s.fittedAmplitude}, {"frequency", s.fittedFrequency}};
  out["wisps"] = s.wisps;
  out["measured"] = s.measured;
  out["realised"] = s.measured > 0 ? Json{{"amplitude", s.realisedAmplitude}, {"frequency", s.realisedFrequency}}
                                   : Json(nullptr);
  return out;
}

/// How well each curve was reproduced (hf/strands/curve_fidelity.h), in millimetres and shares.
Json curveFidelityJson(const PipelineResult& result) {
  Json out = Json::array();
  for (const CurveFidelity& f : curveFidelityOf(result)) {
    Json entry;
    entry["curve"] = f.curve;
    entry["type"] = curveTypeName(f.type);
    entry["length_mm"] = 1000.0 * f.length;
    if (f.type == CurveType::Ponytail) {
      entry["tie_masters"] = f.tieMasters;
      entry["through_tie"] = f.throughTie;
    } else {
      entry["wisp"] = f.wisp;
      entry["mean_distance_mm"] = 1000.0 * f.meanDistance;
      entry["followed_share"] = f.followedShare;
    }
    if (f.curl) entry["curl"] = curlFigures(*f.curl);
    out.push_back(std::move(entry));
  }
  return out;
}

}  // namespace

std::vector<CurveFidelity> curveFidelityOf(const PipelineResult& result) {
  if (!result.curves || !result.grownMasters) return {};
  const std::vector<std::int32_t> none;
  const std::vector<std::int32_t>& curveWisp = result.regions ? result.regions->curveWisp : none;
  std::vector<CurveFidelity> figures = measureCurveFidelity(*result.curves, *result.grownMasters, curveWisp);
  if (result.curls) {
    for (const CurveCurl& curl : *result.curls) {
      if (curl.curve < figures.size()) figures[curl.curve].curl = curl.summary;
    }
  }
  return figures;
}

std::string formatReport(const PipelineResult& result, const HairstyleDocument& document) {
  const RunStatistics stats = statisticsOf(result);
  Json report;
  report["hairflow_report"] = 1;
  report["wisps"] = stats.masters;
  report["masters"] = stats.masters;
  report["members"] = stats.members;
  report["strands"] = stats.strands;
  report["nodes"] = stats.nodes;
  report["curves"] = document.curves.size();
  // What the strand files hold (strands that stopped at their root are left out of them).
  report["exported"] = {{"strands", stats.exported.strands},
                        {"points", stats.exported.points},
                        {"root_only", stats.exported.rootOnly}};

  Json grid = Json::object();
  const FieldStatistics& field = stats.field;
  grid["dims"] = {field.dims[0], field.dims[1], field.dims[2]};
  grid["cell"] = field.cell;
  if (result.field) {
    const Eigen::Vector3d& origin = result.field->grid.origin;
    grid["origin"] = {origin.x(), origin.y(), origin.z()};
  } else {
    grid["origin"] = {0.0, 0.0, 0.0};
  }
  grid["constrained"] = field.constrained;
  grid["reached"] = field.reached;
  grid["blocked"] = field.blocked;
  report["grid"] = grid;
  // How the field was computed, and for a Laplace solve how the solve went.
  report["field"] = {{"method", params::kFieldMethod.choices[static_cast<std::size_t>(document.field.method)]}};
  if (result.laplace) {
    const LaplaceStats& solve = *result.laplace;
    report["laplace"] = {{"seconds", solve.seconds},       {"iterations", solve.iterations},
                         {"residual", solve.residual},     {"converged", solve.converged},
                         {"unknowns", solve.unknowns}};
  }

  // Every curl curve, then every applied curl edit: what was sketched and what the hair has.
  Json curls = Json::array();
  if (result.curls) {
    for (const CurveCurl& c : *result.curls) {
      Json entry = {{"curve", c.curve}};
      entry.update(curlFigures(c.summary));
      curls.push_back(entry);
    }
  }
  if (result.editReports) {
    for (std::size_t e = 0; e < result.editReports->size(); ++e) {
      const EditReport& edit = (*result.editReports)[e];
      if (!edit.applied || !edit.curl) continue;
      Json entry = {{"edit", e}};
      entry.update(curlFigures(*edit.curl));
      curls.push_back(entry);
    }
  }
  report["curls"] = curls;

  // Every document edit: applied, skipped (with why) or stale (its roots name no hair now).
  Json edits = Json::array();
  if (result.editReports) {
    for (std::size_t e = 0; e < result.editReports->size() && e < document.edits.size(); ++e) {
      const EditReport& edit = (*result.editReports)[e];
      const char* status = edit.applied ? "applied" : edit.stale ? "stale" : document.edits[e].enabled ? "skipped" : "disabled";
      edits.push_back({{"edit", e}, {"type", editTypeName(document.edits[e].type)}, {"status", status},
                       {"message", edit.message}});
    }
  }
  report["edits"] = edits;

  report["stop"] = {{"masters", stopHistogram(stats.masterStops)},
                    {"members", stopHistogram(stats.memberStops)}};
  Json seconds = Json::object();
  double total = 0.0;
  for (int s = 0; s < kStageCount; ++s) {
    const double t = result.seconds[static_cast<std::size_t>(s)];
    seconds[stageName(static_cast<Stage>(s))] = t;
    total += t;
  }
  seconds["total"] = total;
  report["seconds"] = seconds;
  report["samples_cache"] = samplesCacheOutcomeName(result.samplesCache);
  report["curve_fidelity"] = curveFidelityJson(result);
  return report.dump(2) + "\n";
}

Expected<void> writeOutput(const PipelineResult& result, const std::filesystem::path& path) {
  const auto format = exportFormatFor(path);
  if (!format) return Unexpected{format.error()};
  if (*format == ExportFormat::Vti) {
    if (!result.field)
      return makeError(ErrorCode::WriteFailed, path.string() + ": the run has no field");
    return writeField(*result.field, path);
  }
  if (!result.masters || !result.members) {
    return makeError(ErrorCode::WriteFailed, path.string() + ": the run has no strands");
  }
  return writeStrands(result.allStrands(), path);
}

}  // namespace hf
