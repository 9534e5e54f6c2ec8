// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli_commands.h"

#include <CLI/CLI.hpp>
#include <cctype>
#include <cstdio>
#include <iostream>

#include "hf/exception.h"
#include "hf/geometry/mannequin.h"
#include "hf/io/document_io.h"
#include "hf/io/mesh_io.h"
#include "hf/io/report.h"
#include "hf/io/strand_export.h"

namespace hf::app {
namespace {

/// Prints the one-line message of a user error and gives exit status 1.
int fail(const std::string& message) {
  std::cerr << "hairflow: " << message << '\n';
  return 1;
}

}  // namespace

Expected<PipelineResult> runDocument(const std::filesystem::path& documentPath,
                                     const GenerateOverrides& overrides, HairstyleDocument* used) {
  auto doc = readDocument(documentPath);
  if (!doc) return Unexpected{doc.error()};
  if (overrides.wisps) doc->wisps.count = *overrides.wisps;
  if (overrides.strands) doc->wisps.strands = *overrides.strands;
  if (overrides.seed) doc->seed = *overrides.seed;
  if (used) *used = *doc;
  Pipeline pipeline;
  return pipeline.run(*doc, documentPath.parent_path());
}

int runCli(int argc, char** argv, const RenderFunction& render) {
  CLI::App cli{"HairFlow: sketch-based vector-field hairstyling (Wang, Sun and Zhang 2009)", "hairflow"};
  cli.require_subcommand(1);

  std::string document;
  std::vector<std::string> outputs;
  std::string report;
  GenerateOverrides overrides;
  auto* generate = cli.add_subcommand("generate", "Grow the hairstyle of a document and write strands and field");
  generate->add_option("document", document, "Hairstyle document (.json)")->required();
  generate->add_option("--out,-o", outputs, "Output files: .vtp .obj .hair .usda (strands), .vti (field)");
  generate->add_option("--report", report, "Write a JSON report: counts, stop reasons, stage times");
  generate->add_option("--wisps", overrides.wisps, "Override wisps.count (K)")->check(CLI::Range(1, 100000));
  generate->add_option("--strands", overrides.strands, "Override wisps.strands (N)")->check(CLI::Range(1, 100000));
  generate->add_option("--seed", overrides.seed, "Override the random seed");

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
      std::vector<std::pair<std::filesystem::path, ExportFormat>> targets;
      for (const auto& o : outputs) {
        auto format = exportFormatFor(o);
        if (!format) return fail(format.error().message);
        targets.emplace_back(o, *format);
      }
      HairstyleDocument used;
      auto result = runDocument(document, overrides, &used);
      if (!result) return fail(document + ": " + result.error().message);
      for (const auto& edit : *result->editReports) {
        if (!edit.applied) std::cerr << "hairflow: warning: " << edit.message << " (edit skipped)\n";
      }
      const StrandSet all = result->allStrands();
      for (const auto& [path, format] : targets) {
        if (auto written = writeOutput(*result, path); !written) return fail(written.error().message);
      }
      const std::string text = formatReport(*result, used);
      if (!report.empty()) {
        if (auto ok = writeFileAtomically(report, text); !ok) return fail(ok.error().message);
      }
      std::cout << "hairflow: " << result->masters->strandCount() << " wisps, " << all.strandCount()
                << " strands, " << all.pointCount() << " nodes";
      for (const auto& [path, format] : targets) std::cout << "; wrote " << path.string();
      std::cout << '\n';
      if (result->masters->pointCount() == result->masters->strandCount()) {
        std::cerr << "hairflow: note: every master stopped at its root"
                  << (used.curves.empty() ? " because the document has no curves (the field is empty)"
                                          : " (the field is weaker than growth.stop at every root)")
                  << '\n';
      }
      return 0;
    }
    if (*renderCmd) {
      std::string extension = std::filesystem::path(png).extension().string();
      for (auto& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (extension != ".png") {
        return fail(png + ": unknown image format '" + extension + "' (expected .png)");
      }
      if (!render) return fail("render: this hairflow was built without the VTK widgets layer");
      auto result = runDocument(renderDoc, {});
      if (!result) return fail(renderDoc + ": " + result.error().message);
      if (auto ok = render(*result, view, width, height, png); !ok) return fail(ok.error().message);
      std::cout << "hairflow: rendered " << view << " view to " << png << '\n';
      return 0;
    }
    if (*headCmd) {
      if (auto ok = writeObjMesh(mannequinHead(), headOut); !ok) return fail(ok.error().message);
      std::cout << "hairflow: wrote the mannequin head to " << headOut << '\n';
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
