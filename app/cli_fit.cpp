// SPDX-License-Identifier: GPL-3.0-or-later
// `hairflow fit`: a hairstyle document fitted to existing strands (issue 11 §4).
#include <CLI/CLI.hpp>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <ostream>
#include <string>
#include <system_error>
#include <vector>

#include "cli_commands.h"
#include "hf/error_text.h"
#include "hf/file_extension.h"
#include "hf/io/atomic_file.h"
#include "hf/io/document_io.h"
#include "hf/io/fit_report.h"
#include "hf/io/strand_import.h"

namespace hf::app {
namespace {

/// The range `--scale` accepts: from micrometres to kilometres per unit, far past any real file.
constexpr double kMinScale = 1e-6;
constexpr double kMaxScale = 1e6;

struct FitArgs {
  std::string strands;
  std::string head;
  std::string base;
  std::string out;
  std::string report;
  int guides = FitOptions{}.guides;
  double scale = 1.0;
};

/// "1.8 mm" for a distance in metres.
std::string mm(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f mm", 1e3 * metres);
  return text;
}

/// `head` as the written document names it: relative to the document's folder when both are
/// on one file system root, else absolute.
std::string headPathFor(const std::filesystem::path& head, const std::filesystem::path& document) {
  std::error_code ec;
  const std::filesystem::path absoluteHead = std::filesystem::weakly_canonical(std::filesystem::absolute(head), ec);
  if (ec) return std::filesystem::absolute(head).generic_string();
  const std::filesystem::path folder =
      std::filesystem::weakly_canonical(std::filesystem::absolute(document).parent_path(), ec);
  if (ec) return absoluteHead.generic_string();
  const std::filesystem::path relative = absoluteHead.lexically_relative(folder);
  return relative.empty() ? absoluteHead.generic_string() : relative.generic_string();
}

/// The document's file names: the head mesh and the separate scalp mesh.
std::array<std::string*, 2> meshPaths(HairstyleDocument& document) {
  return {&document.head.mesh, &document.head.scalp.mesh};
}

/// Every argument checked before the strands are read: file kinds, writable targets, ranges.
Expected<void> checkArgs(const FitArgs& args) {
  if (lowerExtension(args.out) != ".json") {
    return makeError(ErrorCode::BadParameter, args.out + ": the fitted hairstyle is a document: give a .json file name");
  }
  if (auto ok = checkWritableTarget(args.out); !ok) return ok;
  if (!args.report.empty() && args.report != "-") {
    if (auto ok = checkReportTarget(args.report, args.strands); !ok) return ok;
    if (std::filesystem::path(args.report).lexically_normal() == std::filesystem::path(args.out).lexically_normal()) {
      return makeError(ErrorCode::BadParameter, args.report + ": given as both --out and --report");
    }
  }
  if (!(args.scale >= kMinScale && args.scale <= kMaxScale)) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "--scale %g: expected a factor from %g to %g (0.01 for centimetres, 0.001 for millimetres)",
                  args.scale, kMinScale, kMaxScale);
    return makeError(ErrorCode::BadParameter, text);
  }
  std::error_code ec;
  if (!args.base.empty() && std::filesystem::equivalent(args.base, args.out, ec)) {
    return makeError(ErrorCode::BadParameter, args.out + ": is the --base document itself (not replaced by the fit)");
  }
  if (!args.head.empty()) {
    if (!std::filesystem::is_regular_file(args.head, ec)) {
      return makeError(ErrorCode::FileNotFound,
                       args.head + (std::filesystem::exists(args.head, ec) ? ": is not a file" : ": cannot open (no such file)") +
                           " (--head; omit it for the built-in mannequin head)");
    }
  }
  return {};
}

void printSummary(const FitRun& run, const FitArgs& args, std::size_t skipped, std::ostream& summary) {
  std::size_t curls = 0;
  for (const FitGuide& g : run.fit.guides) curls += g.curl ? 1 : 0;
  summary << "hairflow: fitted " << run.fit.guides.size() << " guides (" << run.fit.guides.size() - curls
            << " straight, " << curls << " curl) to " << run.fit.used << " strands of "
            << printable(args.strands) << "; wrote " << printable(args.out);
  if (!args.report.empty() && args.report != "-") summary << " and " << printable(args.report);
  summary << '\n';
  const FitDistances& d = run.distances;
  summary << "hairflow: regrown " << run.grownStrands << " strands: input to grown mean "
            << mm(d.inputToGrown.mean) << ", p90 " << mm(d.inputToGrown.p90) << "; grown to input mean "
            << mm(d.grownToInput.mean) << ", p90 " << mm(d.grownToInput.p90) << '\n';
  if (run.fit.leftOut > 0 || skipped > 0) {
    std::cerr << "hairflow: note: " << run.fit.leftOut + skipped
              << " strands left out (fewer than 2 points, or a root over 2.0 cm from the scalp)\n";
  }
}

int runFit(const FitArgs& args) {
  if (auto ok = checkArgs(args); !ok) return fail(ok.error().message);

  const auto start = std::chrono::steady_clock::now();
  auto imported = importStrands(args.strands);
  if (!imported) return fail(prefixedOnce(args.strands, imported.error().message));
  const double readSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (imported->strands.strandCount() == 0) {
    return fail(args.strands + ": holds no strand of two points or more" +
                (imported->skipped > 0 ? " (" + std::to_string(imported->skipped) + " shorter ones skipped)"
                                       : std::string()));
  }

  // The fit and the check run on the head as given (absolute paths); the written document
  // names its files relative to its own folder.
  HairstyleDocument base;
  if (!args.base.empty()) {
    auto read = readDocument(args.base);
    if (!read) return fail(prefixedOnce(args.base, read.error().message));
    base = fitSettings(std::move(*read), std::filesystem::path(args.base).parent_path());
  }
  if (!args.head.empty()) base.head.mesh = std::filesystem::absolute(args.head).string();
  FitOptions options;
  options.guides = args.guides;
  options.scale = args.scale;
  auto run = fitAndRegrow(imported->strands, base, {}, options, defaultCacheDir());
  if (!run) return fail(run.error().message);

  HairstyleDocument written = run->fit.document;
  for (std::string* mesh : meshPaths(written)) {
    if (!mesh->empty()) *mesh = headPathFor(*mesh, args.out);
  }
  std::vector<StagedFile> staged;
  auto document = StagedFile::create(args.out, formatDocument(written), Durability::Atomic);
  if (!document) return fail(document.error().message);
  staged.push_back(std::move(*document));
  const std::string reportText = formatFitReport(*run, imported->skipped, readSeconds);
  const bool reportToStdout = args.report == "-";
  if (!args.report.empty() && !reportToStdout) {
    auto report = StagedFile::create(args.report, reportText, Durability::Atomic);
    if (!report) return fail(report.error().message);
    staged.push_back(std::move(*report));
  }
  for (auto& file : staged) {
    if (auto ok = file.commit(); !ok) return fail(ok.error().message);
  }
  // With the report on standard output, the summary goes to stderr so the JSON stays clean.
  if (reportToStdout) std::cout << reportText << std::flush;
  printSummary(*run, args, imported->skipped, reportToStdout ? std::cerr : std::cout);
  return 0;
}

}  // namespace

CliVerb addFitCommand(CLI::App& cli) {
  auto args = std::make_shared<FitArgs>();
  auto* fit = cli.add_subcommand(
      "fit", "Fit an editable hairstyle document to strands (.hair .obj .vtp .usda) and measure the hair it grows");
  fit->footer(
      "K guide strands spread over the scalp (farthest-point sampling of the roots) become the document's\n"
      "curves: straight curves with their 3D points, or curl curves where a guide is clearly curled; each\n"
      "guide seeds one wisp. The document is then grown and compared with the input: mean and 90th\n"
      "percentile distance from the input to the grown hair and back, in the summary and --report.\n"
      "A relative head path is written relative to the document's folder.\n\n"
      "Examples:\n"
      "  hairflow fit hair.vtp --out fitted.json --guides 60 --report fit.json\n"
      "  hairflow fit scan.obj --head head.obj --scale 0.01 --out fitted.json   (strands in centimetres)");
  fit->add_option("strands", args->strands, "Strands to fit (.hair, .obj with l records, .vtp, .usda), in the head's coordinates")
      ->required();
  fit->add_option("--head", args->head,
                  "Head mesh the strands grow on (.obj, .ply, .off, .stl; as a document's head.mesh). "
                  "Omitted: the built-in mannequin head");
  fit->add_option("--base", args->base,
                  "Document whose settings (head, grid, field, growth, wisps, seed) the fit keeps; its curves "
                  "and edits are dropped. --head replaces its head mesh");
  fit->add_option("--out,-o", args->out, "Hairstyle document to write (.json)")->required();
  fit->add_option("--guides,-k", args->guides, "K: guide strands, one curve and one wisp each (default 100)")
      ->check(CLI::Range(1, 100000));
  fit->add_option("--scale", args->scale,
                  "Multiplies the strands' coordinates to give metres (0.01 for centimetres; default 1)");
  fit->add_option("--report", args->report,
                  "Write a JSON report (.json, or - for standard output): distances input to grown hair and back (mean, p90, mm), guides, curves "
                  "by kind, seconds");
  return {fit, [args] { return runFit(*args); }};
}

}  // namespace hf::app
