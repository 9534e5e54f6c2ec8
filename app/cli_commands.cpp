// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli_commands.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <initializer_list>
#include <iostream>
#include <optional>
#include <ostream>
#include <string_view>
#include <system_error>

#include "hf/exception.h"
#include "hf/geometry/mannequin.h"
#include "hf/io/atomic_file.h"
#include "hf/io/document_io.h"
#include "hf/io/mesh_io.h"
#include "hf/error_text.h"
#include "hf/file_extension.h"
#include "hf/io/report.h"
#include "hf/io/statistics.h"
#include "hf/io/strand_export.h"

namespace hf::app {

int fail(const std::string& message) {
  std::cerr << "hairflow: " << printable(message) << '\n';
  return 1;
}

std::string prefixedOnce(const std::string& path, const std::string& message) {
  // Core names files with their control characters escaped, text readers with a line ("a.obj:2: ").
  for (const std::string& name : {path, printable(path)}) {
    if (message.compare(0, name.size() + 1, name + ":") == 0) return message;
  }
  return path + ": " + message;
}

Expected<void> checkReportTarget(const std::string& report, const std::string& input) {
  if (lowerExtension(report) != ".json") {
    return makeError(ErrorCode::BadParameter,
                     report + ": the report is JSON: give a .json file name, or - for standard output");
  }
  if (auto ok = checkWritableTarget(report); !ok) return ok;
  std::error_code ec;
  if (std::filesystem::equivalent(report, input, ec)) {
    return makeError(ErrorCode::BadParameter, report + ": is the document itself (not replaced by the report)");
  }
  return {};
}

namespace {

/// `text` with every control character escaped (core's `printable`), so whatever it names (a
/// key, a file name, another library's message) prints as one line.
std::string oneLine(std::string_view text) { return printable(text); }

/// `--seed`: the document's range, [0, 2^64 - 1], digits only (CLI11 would wrap "-1").
CLI::Validator unsignedSeed() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const char* end = text.data() + text.size();
        const auto parsed = std::from_chars(text.data(), end, value);
        if (text.empty() || parsed.ec != std::errc{} || parsed.ptr != end) {
          return "expected an integer from 0 to 18446744073709551615, got '" + text + "'";
        }
        return {};
      },
      "UINT64");
}

}  // namespace

void addOverrideOptions(CLI::App& command, GenerateOverrides& overrides) {
  command.add_option("--wisps", overrides.wisps, "Override wisps.count (K)")->check(CLI::Range(1, 100000));
  command.add_option("--strands", overrides.strands, "Override wisps.strands (N)")->check(CLI::Range(1, 100000));
  command.add_option("--seed", overrides.seed, "Override the random seed (0 to 2^64 - 1)")->check(unsignedSeed());
  command.add_option("--field-method", overrides.fieldMethod, "Override field.method: propagation or laplace")
      ->check(CLI::IsMember(std::vector<std::string>(kFieldMethodNames.begin(), kFieldMethodNames.end())));
}

namespace {

// === The three commands' arguments

struct GenerateArgs {
  std::string document;
  std::vector<std::string> outputs;
  std::string report;
  bool objSegments = false;
  GenerateOverrides overrides;
  std::string cacheDir = defaultCacheDir().string();
  bool noCache = false;
};

struct RenderArgs {
  std::string document;
  std::string png;
  std::string view = "front";
  int width = 1200;
  int height = 900;
};

struct HeadArgs {
  std::string out;
};

CLI::App* addGenerate(CLI::App& cli, GenerateArgs& args) {
  auto* generate = cli.add_subcommand("generate", "Grow the hairstyle of a document and write strands and field");
  generate->add_option("document", args.document, "Hairstyle document (.json)")->required();
  generate->add_option("--out,-o", args.outputs, "Output files: .vtp .obj .hair .usda (strands), .vti (field)");
  generate->add_option("--report", args.report, "Write a JSON report (.json, or - for standard output): counts, stop reasons, stage times");
  generate->add_flag("--obj-segments", args.objSegments,
                     "Write .obj strands as one 2-vertex line per segment (for Blender 3.4's importer)");
  addOverrideOptions(*generate, args.overrides);
  generate->add_option("--cache-dir", args.cacheDir,
                       "Folder of the head-samples cache (default $XDG_CACHE_HOME/hairflow or ~/.cache/hairflow)");
  generate->add_flag("--no-cache", args.noCache, "Build the head samples without reading or writing the cache");
  return generate;
}

CLI::App* addRender(CLI::App& cli, RenderArgs& args) {
  auto* renderCmd = cli.add_subcommand("render", "Render head and hair offscreen to a PNG");
  renderCmd->add_option("document", args.document, "Hairstyle document (.json)")->required();
  renderCmd->add_option("--out,-o", args.png, "PNG file to write")->required();
  renderCmd->add_option("--view", args.view, "front, side, back or top")
      ->check(CLI::IsMember({"front", "side", "back", "top"}));
  renderCmd->add_option("--width", args.width, "Image width in pixels")->check(CLI::Range(16, 8192));
  renderCmd->add_option("--height", args.height, "Image height in pixels")->check(CLI::Range(16, 8192));
  return renderCmd;
}

CLI::App* addHead(CLI::App& cli, HeadArgs& args) {
  auto* headCmd = cli.add_subcommand("head", "Write the built-in mannequin head as OBJ (groups scalp, skin)");
  headCmd->add_option("--out,-o", args.out, "OBJ file to write")->required();
  return headCmd;
}

/// The first word of the command line that names none of `commands`, if it is not an option.
/// (CLI11 answers an unknown first word with "A subcommand is required": this names it instead.)
std::optional<std::string> unknownCommand(int argc, char** argv,
                                          std::initializer_list<CLI::App*> commands) {
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') continue;
    if (std::none_of(commands.begin(), commands.end(), [&word](CLI::App* sub) { return sub->check_name(word); })) {
      return word;
    }
    break;
  }
  return std::nullopt;
}

// === generate

using Targets = std::vector<std::pair<std::filesystem::path, ExportFormat>>;

/// Every `--out` checked before any work, so a typo costs no pipeline run: its format, its
/// folder, and that no file is given twice.
Expected<Targets> checkedTargets(const std::vector<std::string>& outputs) {
  Targets targets;
  for (const auto& o : outputs) {
    auto format = exportFormatFor(o);
    if (!format) return Unexpected{format.error()};
    if (auto ok = checkWritableTarget(o); !ok) return Unexpected{ok.error()};
    for (const auto& [earlier, unused] : targets) {
      if (earlier.lexically_normal() == std::filesystem::path(o).lexically_normal()) {
        return makeError(ErrorCode::BadParameter, o + ": given twice to --out");
      }
    }
    targets.emplace_back(o, *format);
  }
  return targets;
}

/// Every output goes to its temporary first; the targets are replaced only once all are
/// written, so a failure (or a signal) leaves every previous file as it was. `reportFile` is
/// empty when no report file is written.
Expected<void> writeOutputs(const PipelineResult& result, const StrandSet& all, const Targets& targets,
                            const ExportOptions& exportOptions, const std::string& reportFile,
                            const std::string& reportText) {
  std::vector<StagedFile> staged;
  for (const auto& [path, format] : targets) {
    auto bytes = format == ExportFormat::Vti ? Expected<std::string>(formatVti(*result.field))
                                             : formatStrands(all, format, path, exportOptions);
    if (!bytes) return Unexpected{bytes.error()};
    auto file = StagedFile::create(path, *bytes, Durability::Atomic);
    if (!file) return Unexpected{file.error()};
    staged.push_back(std::move(*file));
  }
  if (!reportFile.empty()) {
    auto file = StagedFile::create(reportFile, reportText, Durability::Atomic);
    if (!file) return Unexpected{file.error()};
    staged.push_back(std::move(*file));
  }
  for (auto& file : staged) {
    if (auto ok = file.commit(); !ok) return ok;
  }
  return {};
}

/// The one-line summary of a run on `summary`, then notes on stderr about strands the strand
/// files leave out and masters that never grew.
void printSummary(const RunStatistics& stats, const Targets& targets, const HairstyleDocument& used,
                  std::ostream& summary) {
  summary << "hairflow: " << stats.masters << " wisps, " << stats.strands << " strands, " << stats.nodes
          << " nodes";
  for (const auto& [path, format] : targets) summary << "; wrote " << oneLine(path.string());
  summary << '\n';
  const ExportCounts& exported = stats.exported;
  const bool writesStrands = std::any_of(targets.begin(), targets.end(),
                                         [](const auto& t) { return t.second != ExportFormat::Vti; });
  if (writesStrands && exported.rootOnly > 0 && exported.strands > 0) {
    std::cerr << "hairflow: note: " << exported.rootOnly
              << " strands stopped at their root and are left out of the strand files ("
              << exported.strands << " strands, " << exported.points << " points written)\n";
  }
  if (stats.masterNodes == stats.masters) {
    std::cerr << "hairflow: note: every master stopped at its root"
              << (used.curves.empty() ? " because the document has no curves (the field is empty)"
                                      : " (the field is weaker than growth.stop at every root)")
              << '\n';
  }
}

int runGenerate(const GenerateArgs& args) {
  auto targets = checkedTargets(args.outputs);
  if (!targets) return fail(targets.error().message);
  const bool reportToStdout = args.report == "-";
  if (!args.report.empty() && !reportToStdout) {
    if (auto ok = checkReportTarget(args.report, args.document); !ok) return fail(ok.error().message);
  }

  HairstyleDocument used;
  const std::filesystem::path cacheDir = args.noCache ? std::filesystem::path() : std::filesystem::path(args.cacheDir);
  auto result = runDocument(args.document, args.overrides, &used, cacheDir);
  if (!result) return fail(prefixedOnce(args.document, result.error().message));
  for (const auto& edit : *result->editReports) {
    if (!edit.applied) std::cerr << "hairflow: warning: " << oneLine(edit.message) << " (edit skipped)\n";
  }
  const StrandSet all = result->allStrands();
  const ExportOptions exportOptions{.obj = {.segments = args.objSegments}};
  const std::string text = formatReport(*result, used);
  const std::string reportFile = reportToStdout ? std::string() : args.report;
  if (auto ok = writeOutputs(*result, all, *targets, exportOptions, reportFile, text); !ok) {
    return fail(ok.error().message);
  }
  if (reportToStdout) std::cout << text << std::flush;

  // With the report on standard output, the summary goes to stderr so the JSON stays clean.
  printSummary(statisticsOf(*result), *targets, used, reportToStdout ? std::cerr : std::cout);
  return 0;
}

// === render and head

int runRender(const RenderArgs& args, const RenderFunction& render) {
  const std::string extension = lowerExtension(args.png);
  if (extension != ".png") {
    return fail(args.png + ": unknown image format '" + extension + "' (expected .png)");
  }
  if (auto ok = checkWritableTarget(args.png); !ok) return fail(ok.error().message);
  if (!render) return fail("render: this hairflow was built without the VTK widgets layer");
  auto result = runDocument(args.document, {}, nullptr, defaultCacheDir());
  if (!result) return fail(prefixedOnce(args.document, result.error().message));
  if (auto ok = render(*result, args.view, args.width, args.height, args.png); !ok) {
    return fail(ok.error().message);
  }
  std::cout << "hairflow: rendered " << args.view << " view to " << oneLine(args.png) << '\n';
  return 0;
}

int runHead(const HeadArgs& args) {
  const std::string extension = lowerExtension(args.out);
  if (extension != ".obj") {
    return fail(args.out + ": unknown mesh format '" + extension + "' (expected .obj)");
  }
  if (auto ok = writeObjMesh(mannequinHead(), args.out); !ok) return fail(ok.error().message);
  std::cout << "hairflow: wrote the mannequin head to " << oneLine(args.out) << '\n';
  return 0;
}

}  // namespace

std::filesystem::path defaultCacheDir() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && *xdg) return std::filesystem::path(xdg) / "hairflow";
  const char* home = std::getenv("HOME");
  if (home && *home) return std::filesystem::path(home) / ".cache" / "hairflow";
  return {};
}

Expected<PipelineResult> runDocument(const std::filesystem::path& documentPath,
                                     const GenerateOverrides& overrides, HairstyleDocument* used,
                                     const std::filesystem::path& cacheDir) {
  auto doc = readDocument(documentPath);
  if (!doc) return Unexpected{doc.error()};
  if (overrides.strands) doc->wisps.strands = *overrides.strands;
  if (overrides.seed) doc->seed = *overrides.seed;
  for (std::size_t i = 0; overrides.fieldMethod && i < kFieldMethodNames.size(); ++i) {
    if (*overrides.fieldMethod == kFieldMethodNames[i]) setChoiceIndex(*doc, params::kFieldMethod, i);
  }
  Pipeline pipeline(PipelineOptions{cacheDir});
  if (overrides.wisps) {
    // Edits keep their hair at the new count: old edits get their roots from a run as saved.
    auto counted = withWispCount(pipeline, *doc, *overrides.wisps, documentPath.parent_path());
    if (!counted) return Unexpected{counted.error()};
    *doc = std::move(*counted);
  }
  if (used) *used = *doc;
  return pipeline.run(*doc, documentPath.parent_path());
}

int runCli(int argc, char** argv, const RenderFunction& render) {
  // A run stopped with Ctrl-C or kill leaves no temporary beside its outputs.
  removeTemporariesOnSignals();

  CLI::App cli{"HairFlow: sketch-based vector-field hairstyling (Wang, Sun and Zhang 2009)", "hairflow"};
  cli.require_subcommand(1);
  GenerateArgs generateArgs;
  RenderArgs renderArgs;
  HeadArgs headArgs;
  CLI::App* generate = addGenerate(cli, generateArgs);
  CLI::App* renderCmd = addRender(cli, renderArgs);
  CLI::App* headCmd = addHead(cli, headArgs);
  const CliVerb fit = addFitCommand(cli);
  const CliVerb layers = addLayersCommand(cli);
  const CliVerb trace = addTraceCommand(cli);
  if (const auto word =
          unknownCommand(argc, argv, {generate, renderCmd, headCmd, fit.command, layers.command, trace.command})) {
    return fail("unknown command '" + *word +
                "' (expected generate, render, head, fit, layers or trace; see hairflow --help)");
  }

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help prints the help and succeeds; every other parse error is a user error: one line,
    // status 1, as for a bad document.
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return cli.exit(e);
    return fail(std::string(e.what()) + " (see hairflow --help)");
  }

  try {
    if (*generate) return runGenerate(generateArgs);
    if (*renderCmd) return runRender(renderArgs, render);
    if (*headCmd) return runHead(headArgs);
    if (*fit.command) return fit.run();
    if (*layers.command) return layers.run();
    if (*trace.command) return trace.run();
  } catch (const hf::Exception& e) {
    return fail(e.what());
  } catch (const std::bad_alloc&) {
    return fail("out of memory: lower wisps.count, wisps.strands or the grid resolution");
  } catch (const std::exception& e) {
    return fail(std::string("internal error: ") + e.what());
  }
  return 0;
}

}  // namespace hf::app
