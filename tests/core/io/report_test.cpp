// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/io/report.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "hf/io/strand_export.h"
#include "hf/pipeline.h"
#include "support/builders.h"

namespace hf {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr double kSecondsTol = 1e-9;

/// One small run on the built-in head: two straight curves, 12 wisps of 4 strands.
struct SmallRun {
  HairstyleDocument document;
  PipelineResult result;
};

SmallRun smallRun(FieldMethod method = FieldMethod::Propagation) {
  const auto head = test::mannequinHeadModel();
  SmallRun run;
  run.document =
      test::documentWith({test::fallingCurve(*head, 0), test::fallingCurve(*head, 90)}, 12, 4);
  run.document.field.method = method;
  Pipeline pipeline;
  auto result = pipeline.run(run.document, ".");
  if (!result) throw std::runtime_error(result.error().message);
  run.result = *result;
  return run;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A fresh folder under the system temp folder for one test (random suffix: parallel runs).
fs::path freshFolder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() / (std::string("hf_report_") + info->name() + "_" +
                                                    std::to_string(std::random_device{}()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(Report, CountsGridAndStopsMatchTheResult) {
  const SmallRun run = smallRun();
  const PipelineResult& r = run.result;
  const Json report = Json::parse(formatReport(r, run.document));
  EXPECT_EQ(report["hairflow_report"], 1);
  EXPECT_EQ(report["wisps"], 12);
  EXPECT_EQ(report["masters"], r.masters->strandCount());
  EXPECT_EQ(report["members"], r.members->strandCount());
  EXPECT_EQ(report["strands"], r.allStrands().strandCount());
  EXPECT_EQ(report["nodes"], r.allStrands().pointCount());
  EXPECT_EQ(report["curves"], 2);
  // One fidelity entry per curve, with the figures of its type.
  ASSERT_EQ(report["curve_fidelity"].size(), 2u);
  for (std::size_t c = 0; c < 2; ++c) {
    const Json& f = report["curve_fidelity"][c];
    EXPECT_EQ(f["curve"], c);
    EXPECT_EQ(f["type"], curveTypeName(run.document.curves[c].type));
    EXPECT_GT(f["length_mm"].get<double>(), 0.0);
    if (run.document.curves[c].type == CurveType::Ponytail) {
      EXPECT_GE(f["through_tie"].get<double>(), 0.0);
    } else {
      EXPECT_GE(f["mean_distance_mm"].get<double>(), 0.0);
      EXPECT_GE(f["followed_share"].get<double>(), 0.0);
      EXPECT_LE(f["followed_share"].get<double>(), 1.0);
    }
  }

  const Grid& g = r.field->grid;
  const Json& grid = report["grid"];
  EXPECT_EQ(grid["dims"], Json::array({g.dims[0], g.dims[1], g.dims[2]}));
  EXPECT_EQ(grid["cell"].get<double>(), g.cell);
  // The origin is written with round-trip precision, so it reads back exactly.
  ASSERT_EQ(grid["origin"].size(), 3u);
  for (int a = 0; a < 3; ++a)
    EXPECT_EQ(grid["origin"][static_cast<std::size_t>(a)].get<double>(), g.origin[a]);
  std::size_t constrained = 0;
  for (const auto c : r.field->constrained) constrained += c;
  EXPECT_EQ(grid["constrained"], constrained);
  EXPECT_GT(grid["reached"].get<std::size_t>(), constrained);
  EXPECT_GT(grid["blocked"].get<std::size_t>(), 0u);

  std::size_t masterStops = 0, memberStops = 0;
  for (int i = 0; i < kStopReasonCount; ++i) {
    const char* name = stopReasonName(static_cast<StopReason>(i));
    masterStops += report["stop"]["masters"][name].get<std::size_t>();
    memberStops += report["stop"]["members"][name].get<std::size_t>();
  }
  EXPECT_EQ(masterStops, r.masters->strandCount());
  EXPECT_EQ(memberStops, r.members->strandCount());

  double total = 0.0;
  for (int s = 0; s < kStageCount; ++s)
    total += report["seconds"][stageName(static_cast<Stage>(s))].get<double>();
  EXPECT_NEAR(report["seconds"]["total"].get<double>(), total, kSecondsTol);
}

TEST(Report, FieldMethodAndTheLaplaceSolve) {
  const Json propagation = Json::parse(formatReport(smallRun().result, smallRun().document));
  EXPECT_EQ(propagation["field"], Json({{"method", "propagation"}}));
  EXPECT_FALSE(propagation.contains("laplace"));

  const SmallRun run = smallRun(FieldMethod::Laplace);
  ASSERT_TRUE(run.result.laplace.has_value());
  const LaplaceStats& stats = *run.result.laplace;
  const Json report = Json::parse(formatReport(run.result, run.document));
  EXPECT_EQ(report["field"]["method"], "laplace");
  const Json& laplace = report["laplace"];
  EXPECT_EQ(laplace["iterations"], stats.iterations);
  EXPECT_GT(laplace["iterations"].get<int>(), 0);
  EXPECT_EQ(laplace["unknowns"], stats.unknowns);
  EXPECT_EQ(laplace["unknowns"].get<std::int64_t>(),
            report["grid"]["reached"].get<std::int64_t>() - report["grid"]["constrained"].get<std::int64_t>());
  EXPECT_EQ(laplace["converged"], true);
  EXPECT_EQ(laplace["residual"].get<double>(), stats.residual);
  EXPECT_LE(stats.residual, LaplaceOptions{}.tolerance);
  EXPECT_EQ(laplace["seconds"].get<double>(), stats.seconds);
  EXPECT_GT(stats.seconds, 0.0);
}

TEST(Report, KeysKeepTheirOrder) {
  const SmallRun run = smallRun();
  const std::string text = formatReport(run.result, run.document);
  std::vector<std::size_t> at;
  for (const char* key :
       {"\"hairflow_report\"", "\"wisps\"", "\"masters\"", "\"members\"", "\"strands\"",
        "\"nodes\"", "\"curves\"", "\"grid\"", "\"field\"", "\"curls\"", "\"edits\"", "\"stop\"", "\"seconds\"", "\"curve_fidelity\""}) {
    at.push_back(text.find(key));
    ASSERT_NE(at.back(), std::string::npos) << key;
  }
  EXPECT_TRUE(std::is_sorted(at.begin(), at.end()));
  EXPECT_EQ(text.back(), '\n');
}

TEST(WriteOutput, WritesStrandsAndFieldByExtension) {
  const SmallRun run = smallRun();
  const fs::path dir = freshFolder();
  const StrandSet all = run.result.allStrands();
  ASSERT_TRUE(writeOutput(run.result, dir / "s.obj").has_value());
  ASSERT_TRUE(writeOutput(run.result, dir / "f.VTI").has_value());
  ASSERT_TRUE(writeOutput(run.result, dir / "s.hair").has_value());

  EXPECT_EQ(readText(dir / "s.obj"), formatObj(all));
  EXPECT_EQ(readText(dir / "f.VTI"), formatVti(*run.result.field));
  EXPECT_EQ(readText(dir / "s.hair"), formatHair(all));
  fs::remove_all(dir);
}

TEST(WriteOutput, UnknownExtensionIsAnErrorNamingIt) {
  const SmallRun run = smallRun();
  const auto written = writeOutput(run.result, "nowhere/x.xyz");
  ASSERT_FALSE(written.has_value());
  EXPECT_EQ(
      written.error().message,
      "nowhere/x.xyz: unknown output format '.xyz' (expected .vtp, .obj, .hair, .usda or .vti)");
  EXPECT_FALSE(fs::exists("nowhere"));
}

TEST(WriteOutput, ARunWithoutResultsIsAnErrorNotACrash) {
  const PipelineResult empty;
  const auto strands = writeOutput(empty, "x.vtp");
  ASSERT_FALSE(strands.has_value());
  EXPECT_EQ(strands.error().message, "x.vtp: the run has no strands");
  const auto field = writeOutput(empty, "x.vti");
  ASSERT_FALSE(field.has_value());
  EXPECT_EQ(field.error().message, "x.vti: the run has no field");
}

}  // namespace
}  // namespace hf
