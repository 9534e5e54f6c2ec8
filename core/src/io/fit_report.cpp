// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/io/fit_report.h"

#include <chrono>
#include <nlohmann/json.hpp>
#include <utility>

#include "hf/io/head_io.h"
#include "hf/pipeline.h"

namespace hf {
namespace {

using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

Json millimetres(const DistanceSummary& d) {
  return {{"points", d.points}, {"mean_mm", 1e3 * d.mean}, {"p90_mm", 1e3 * d.p90}, {"max_mm", 1e3 * d.max}};
}

}  // namespace

HairstyleDocument fitSettings(HairstyleDocument document, const std::filesystem::path& folder) {
  document.curves.clear();
  document.edits.clear();
  for (std::string* mesh : {&document.head.mesh, &document.head.scalp.mesh}) {
    if (!mesh->empty()) *mesh = std::filesystem::absolute(folder / *mesh).string();
  }
  return document;
}

Expected<FitRun> fitAndRegrow(const StrandSet& strands, const HairstyleDocument& base,
                              const std::filesystem::path& baseDir, const FitOptions& options,
                              const std::filesystem::path& cacheDir) {
  FitRun run;
  run.inputStrands = strands.strandCount();
  run.inputPoints = strands.pointCount();
  auto start = Clock::now();
  auto head = loadHead(base.head, baseDir);
  if (!head) return Unexpected{head.error()};
  auto fit = fitHairstyle(strands, **head, base, options);
  if (!fit) return Unexpected{fit.error()};
  run.fit = std::move(*fit);
  run.fitSeconds = secondsSince(start);

  start = Clock::now();
  Pipeline pipeline(PipelineOptions{cacheDir});
  auto grown = pipeline.run(run.fit.document, baseDir);
  if (!grown) return Unexpected{grown.error()};
  const StrandSet hair = grown->allStrands();
  run.growSeconds = secondsSince(start);
  run.grownStrands = hair.strandCount();
  run.grownPoints = hair.pointCount();
  if (hair.pointCount() == 0) {
    return makeError(ErrorCode::BadDocument, "fit: the fitted document grows no hair");
  }

  start = Clock::now();
  run.distances = fitDistances(scaledStrands(strands, options.scale), hair);
  run.measureSeconds = secondsSince(start);
  return run;
}

std::string formatFitReport(const FitRun& run, std::size_t skipped, double readSeconds) {
  Json report;
  report["hairflow_fit_report"] = 1;
  report["input"] = {{"strands", run.inputStrands},
                     {"points", run.inputPoints},
                     {"skipped", skipped},
                     {"used", run.fit.used},
                     {"left_out", run.fit.leftOut}};
  std::size_t curls = 0;
  Json guides = Json::array();
  for (const FitGuide& g : run.fit.guides) {
    curls += g.curl ? 1 : 0;
    Json entry = {{"strand", g.strand}, {"members", g.members}, {"curl", g.curl}};
    if (g.curl) {
      entry["amplitude_mm"] = 1e3 * g.amplitude;
      entry["frequency_per_m"] = g.frequency;
    }
    guides.push_back(std::move(entry));
  }
  report["guides"] = run.fit.guides.size();
  report["curves"] = {{"straight", run.fit.guides.size() - curls}, {"curl", curls}};
  report["wisps"] = {{"count", run.fit.document.wisps.count}, {"strands", run.fit.document.wisps.strands}};
  report["grown"] = {{"strands", run.grownStrands}, {"points", run.grownPoints}};
  report["distance"] = {{"input_to_grown", millimetres(run.distances.inputToGrown)},
                        {"grown_to_input", millimetres(run.distances.grownToInput)}};
  report["seconds"] = {{"read", readSeconds},
                       {"fit", run.fitSeconds},
                       {"grow", run.growSeconds},
                       {"measure", run.measureSeconds}};
  report["guide_strands"] = std::move(guides);
  return report.dump(2) + "\n";
}

}  // namespace hf
