// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/io/fit_report.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "hf/io/document_io.h"
#include "hf/pipeline.h"
#include "support/builders.h"

namespace hf {
namespace {

constexpr double kCentimetre = 0.01;

/// fig14_five_straight grown with 20 wisps of 5 strands: the strands a fit starts from.
StrandSet ownOutput() {
  auto doc = readDocument(test::dataPath("styles/fig14_five_straight.json"));
  EXPECT_TRUE(doc.has_value());
  doc->wisps.count = 20;
  doc->wisps.strands = 5;
  Pipeline pipeline;
  auto run = pipeline.run(*doc, test::dataPath("styles"));
  EXPECT_TRUE(run.has_value()) << (run ? "" : run.error().message);
  return run ? run->allStrands() : StrandSet{};
}

TEST(FitReport, FitAndRegrowMeasuresBothWaysAndTheReportSaysSo) {
  const StrandSet input = ownOutput();
  ASSERT_GT(input.strandCount(), 0u);
  FitOptions options;
  options.guides = 20;
  const auto run = fitAndRegrow(input, HairstyleDocument{}, {}, options);
  ASSERT_TRUE(run.has_value()) << run.error().message;
  EXPECT_EQ(run->inputStrands, input.strandCount());
  EXPECT_EQ(run->inputPoints, input.pointCount());
  EXPECT_EQ(run->fit.guides.size(), 20u);
  EXPECT_GT(run->grownStrands, 0u);
  EXPECT_EQ(run->distances.inputToGrown.points, input.pointCount());
  EXPECT_EQ(run->distances.grownToInput.points, run->grownPoints);
  EXPECT_LT(run->distances.inputToGrown.mean, kCentimetre);
  EXPECT_LT(run->distances.grownToInput.mean, kCentimetre);

  const auto report = nlohmann::json::parse(formatFitReport(*run, 3, 0.25));
  EXPECT_EQ(report["hairflow_fit_report"], 1);
  EXPECT_EQ(report["input"]["strands"], input.strandCount());
  EXPECT_EQ(report["input"]["skipped"], 3);
  EXPECT_EQ(report["guides"], 20);
  EXPECT_EQ(report["curves"]["straight"].get<int>() + report["curves"]["curl"].get<int>(), 20);
  EXPECT_EQ(report["guide_strands"].size(), 20u);
  EXPECT_NEAR(report["distance"]["input_to_grown"]["mean_mm"].get<double>(), 1e3 * run->distances.inputToGrown.mean, 1e-9);
  EXPECT_NEAR(report["distance"]["grown_to_input"]["p90_mm"].get<double>(), 1e3 * run->distances.grownToInput.p90, 1e-9);
  EXPECT_EQ(report["seconds"]["read"], 0.25);
}

TEST(FitReport, ErrorsOfTheHeadAndTheFitPassThrough) {
  const StrandSet input = ownOutput();
  HairstyleDocument base;
  base.head.mesh = "no_such_head.obj";
  const auto noHead = fitAndRegrow(input, base, {}, FitOptions{});
  ASSERT_FALSE(noHead.has_value());
  EXPECT_NE(noHead.error().message.find("no_such_head.obj"), std::string::npos) << noHead.error().message;
  FitOptions tooMany;
  tooMany.guides = static_cast<int>(input.strandCount()) + 1;
  const auto fit = fitAndRegrow(input, HairstyleDocument{}, {}, tooMany);
  ASSERT_FALSE(fit.has_value());
  EXPECT_EQ(fit.error().message.rfind("fit: --guides ", 0), 0u) << fit.error().message;
}

TEST(FitReport, FitSettingsDropCurvesAndEditsAndAnchorTheMeshes) {
  auto doc = readDocument(test::dataPath("styles/fig13_cut.json"));
  ASSERT_TRUE(doc.has_value()) << doc.error().message;
  ASSERT_FALSE(doc->curves.empty());
  ASSERT_FALSE(doc->edits.empty());
  doc->head.mesh = "heads/h.obj";
  doc->head.scalp.mesh = "/abs/scalp.obj";
  const HairstyleDocument settings = fitSettings(*doc, "/styles");
  EXPECT_TRUE(settings.curves.empty());
  EXPECT_TRUE(settings.edits.empty());
  EXPECT_EQ(settings.head.mesh, "/styles/heads/h.obj");
  EXPECT_EQ(settings.head.scalp.mesh, "/abs/scalp.obj");
  EXPECT_EQ(settings.grid, doc->grid);
  EXPECT_EQ(settings.seed, doc->seed);
  EXPECT_TRUE(fitSettings(HairstyleDocument{}, "/styles").head.mesh.empty());  // the mannequin stays built in
}

}  // namespace
}  // namespace hf
