// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli_commands.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <iostream>
#include <string_view>
#include <system_error>

#include "hf/exception.h"
#include "hf/geometry/mannequin.h"
#include "hf/io/atomic_file.h"
#include "hf/io/document_io.h"
#include "hf/io/mesh_io.h"
#include "hf/error_text.h"
#include "hf/io/report.h"
#include "hf/io/strand_export.h"

namespace hf::app {
namespace {

/// `text` with every control character escaped (core's `printable`), so whatever it names (a
/// key, a file name, another library's message) prints as one line.
std::string oneLine(std::string_view text) { return printable(text); }

/// Prints the one-line message of a user error and gives exit status 1.
int fail(const std::string& message) {
  std::cerr << "hairflow: " << oneLine(message) << '\n';
  return 1;
}

/// `message` about `path`, naming the path once: readers that already name it are left alone.
std::string prefixedOnce(const std::string& path, const std::string& message) {
  // Core names files with their control characters escaped.
  for (const std::string& name : {path, printable(path)}) {
    if (message.compare(0, name.size() + 2, name + ": ") == 0) return message;
  }
  return path + ": " + message;
}

std::string lowerExtension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  for (auto& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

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

  std::string document;
  std::vector<std::string> outputs;
  std::string report;
  bool objSegments = false;
  GenerateOverrides overrides;
  auto* generate = cli.add_subcommand("generate", "Grow the hairstyle of a document and write strands and field");
  generate->add_option("document", document, "Hairstyle document (.json)")->required();
  generate->add_option("--out,-o", outputs, "Output files: .vtp .obj .hair .usda (strands), .vti (field)");
  generate->add_option("--report", report, "Write a JSON report (.json, or - for standard output): counts, stop reasons, stage times");
  generate->add_flag("--obj-segments", objSegments,
                     "Write .obj strands as one 2-vertex line per segment (for Blender 3.4's importer)");
  generate->add_option("--wisps", overrides.wisps, "Override wisps.count (K)")->check(CLI::Range(1, 100000));
  generate->add_option("--strands", overrides.strands, "Override wisps.strands (N)")->check(CLI::Range(1, 100000));
  generate->add_option("--seed", overrides.seed, "Override the random seed (0 to 2^64 - 1)")->check(unsignedSeed());
  std::string cacheDir = defaultCacheDir().string();
  bool noCache = false;
  generate->add_option("--cache-dir", cacheDir,
                       "Folder of the head-samples cache (default $XDG_CACHE_HOME/hairflow or ~/.cache/hairflow)");
  generate->add_flag("--no-cache", noCache, "Build the head samples without reading or writing the cache");

  std::string renderDoc, png, view = "front";
  int width = 1200, height = 900;
  auto* renderCmd = cli.add_subcommand("render", "Render head and hair offscreen to a PNG");
  renderCmd->add_option("document", renderDoc, "Hairstyle document (.json)")->required();
  renderCmd->add_option("--out,-o", png, "PNG file to write")->required();
  renderCmd->add_option("--view", view, "front, side, back or top")
      ->check(CLI::IsMember({"front", "side", "back", "top"}));
  renderCmd->add_option("--width", width, "Image width in pixels")->check(CLI::Range(16, 8192));
  renderCmd->add_option("--height", height, "Image height in pixels")->check(CLI::Range(16, 8192));

  std::string headOut;
  auto* headCmd = cli.add_subcommand("head", "Write the built-in mannequin head as OBJ (groups scalp, skin)");
  headCmd->add_option("--out,-o", headOut, "OBJ file to write")->required();

  // CLI11 answers an unknown first word with "A subcommand is required": name it instead.
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') continue;
    const auto known = {generate, renderCmd, headCmd};
    if (std::none_of(known.begin(), known.end(), [&word](CLI::App* sub) { return sub->check_name(word); })) {
      return fail("unknown command '" + word + "' (expected generate, render or head; see hairflow --help)");
    }
    break;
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
    if (*generate) {
      // Every output is checked before any work: a typo costs no pipeline run.
      std::vector<std::pair<std::filesystem::path, ExportFormat>> targets;
      for (const auto& o : outputs) {
        auto format = exportFormatFor(o);
        if (!format) return fail(format.error().message);
        if (auto ok = checkWritableTarget(o); !ok) return fail(ok.error().message);
        for (const auto& [earlier, unused] : targets) {
          if (earlier.lexically_normal() == std::filesystem::path(o).lexically_normal()) {
            return fail(o + ": given twice to --out");
          }
        }
        targets.emplace_back(o, *format);
      }
      const bool reportToStdout = report == "-";
      if (!report.empty() && !reportToStdout) {
        if (lowerExtension(report) != ".json") {
          return fail(report + ": the report is JSON: give a .json file name, or - for standard output");
        }
        if (auto ok = checkWritableTarget(report); !ok) return fail(ok.error().message);
        std::error_code ec;
        if (std::filesystem::equivalent(report, document, ec)) {
          return fail(report + ": is the document itself (not replaced by the report)");
        }
      }

      HairstyleDocument used;
      auto result = runDocument(document, overrides, &used, noCache ? std::filesystem::path() : std::filesystem::path(cacheDir));
      if (!result) return fail(prefixedOnce(document, result.error().message));
      for (const auto& edit : *result->editReports) {
        if (!edit.applied) std::cerr << "hairflow: warning: " << oneLine(edit.message) << " (edit skipped)\n";
      }
      const StrandSet all = result->allStrands();
      const ExportOptions exportOptions{.obj = {.segments = objSegments}};

      // Every output goes to its temporary first; the targets are replaced only once all are
      // written, so a failure (or a signal) leaves every previous file as it was.
      std::vector<StagedFile> staged;
      for (const auto& [path, format] : targets) {
        auto bytes = format == ExportFormat::Vti ? Expected<std::string>(formatVti(*result->field))
                                                 : formatStrands(all, format, path, exportOptions);
        if (!bytes) return fail(bytes.error().message);
        auto file = StagedFile::create(path, *bytes, Durability::Atomic);
        if (!file) return fail(file.error().message);
        staged.push_back(std::move(*file));
      }
      const std::string text = formatReport(*result, used);
      if (!report.empty() && !reportToStdout) {
        auto file = StagedFile::create(report, text, Durability::Atomic);
        if (!file) return fail(file.error().message);
        staged.push_back(std::move(*file));
      }
      for (auto& file : staged) {
        if (auto ok = file.commit(); !ok) return fail(ok.error().message);
      }
      if (reportToStdout) std::cout << text << std::flush;

      // With the report on standard output, the summary goes to stderr so the JSON stays clean.
      std::ostream& summary = reportToStdout ? std::cerr : std::cout;
      summary << "hairflow: " << result->masters->strandCount() << " wisps, " << all.strandCount()
              << " strands, " << all.pointCount() << " nodes";
      for (const auto& [path, format] : targets) summary << "; wrote " << oneLine(path.string());
      summary << '\n';
      const ExportCounts exported = exportedCounts(all);
      const bool writesStrands = std::any_of(targets.begin(), targets.end(),
                                             [](const auto& t) { return t.second != ExportFormat::Vti; });
      if (writesStrands && exported.rootOnly > 0 && exported.strands > 0) {
        std::cerr << "hairflow: note: " << exported.rootOnly
                  << " strands stopped at their root and are left out of the strand files ("
                  << exported.strands << " strands, " << exported.points << " points written)\n";
      }
      if (result->masters->pointCount() == result->masters->strandCount()) {
        std::cerr << "hairflow: note: every master stopped at its root"
                  << (used.curves.empty() ? " because the document has no curves (the field is empty)"
                                          : " (the field is weaker than growth.stop at every root)")
                  << '\n';
      }
      return 0;
    }
    if (*renderCmd) {
      const std::string extension = lowerExtension(png);
      if (extension != ".png") {
        return fail(png + ": unknown image format '" + extension + "' (expected .png)");
      }
      if (auto ok = checkWritableTarget(png); !ok) return fail(ok.error().message);
      if (!render) return fail("render: this hairflow was built without the VTK widgets layer");
      auto result = runDocument(renderDoc, {}, nullptr, defaultCacheDir());
      if (!result) return fail(prefixedOnce(renderDoc, result.error().message));
      if (auto ok = render(*result, view, width, height, png); !ok) return fail(ok.error().message);
      std::cout << "hairflow: rendered " << view << " view to " << oneLine(png) << '\n';
      return 0;
    }
    if (*headCmd) {
      const std::string extension = lowerExtension(headOut);
      if (extension != ".obj") {
        return fail(headOut + ": unknown mesh format '" + extension + "' (expected .obj)");
      }
      if (auto ok = writeObjMesh(mannequinHead(), headOut); !ok) return fail(ok.error().message);
      std::cout << "hairflow: wrote the mannequin head to " << oneLine(headOut) << '\n';
      return 0;
    }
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
