// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/io/document_io.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <csignal>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include "support/temp_dir.h"

namespace hf {
namespace {

namespace fs = std::filesystem;

// === Builders

Stroke sampleStroke(double shift, std::size_t count) {
  Stroke stroke;
  stroke.camera.position = {0.31, 0.42 + shift, 1.1};
  stroke.camera.focalPoint = {0.0, 0.19, -0.01};
  stroke.camera.viewUp = {0.0, 0.99, 0.1};
  stroke.camera.viewAngle = 27.5;
  stroke.camera.width = 1024;
  stroke.camera.height = 768;
  for (std::size_t i = 0; i < count; ++i) {
    const double t = static_cast<double>(i);
    stroke.points.emplace_back(100.25 + 10.0 * t + shift, 200.5 + 0.1 * t);
  }
  return stroke;
}

/// A document in which every field differs from its default, with awkward doubles.
HairstyleDocument fullDocument() {
  HairstyleDocument doc;
  doc.head.mesh = "heads/lps_head.obj";
  doc.head.scale = 0.001;
  doc.head.scalp.mesh = "heads/lps scalp \"v2\".obj";
  doc.head.scalp.rule = HairlineRule{0.1 + 0.2, 0.04, -0.25};
  doc.grid = GridSpec{0.0061, 0.1};
  doc.field = FieldSpec{0.9, Sampling::Trilinear, 0.02, FieldMethod::Laplace};
  doc.growth = GrowthSpec{1.0 / 3.0, 0.125, 250};
  doc.wisps.count = 64;
  doc.wisps.strands = 80;
  doc.wisps.density = 0.5;
  doc.wisps.lengthSpread = 0;
  doc.wisps.deviation = {{0.0, 0.5}, {0.3, 1.25}, {1.0, 3.0}};
  doc.wisps.twist = -15.5;
  doc.seed = 12345678901234567890ULL;

  HairCurve straight;
  straight.points = {{0.01, 0.3, 0.02}, {0.02, 0.25, 0.1}, {1e-9, -0.1, 0.123456789012345}};
  HairCurve stroked;
  stroked.stroke = sampleStroke(0.0, 4);
  HairCurve ponytail;
  ponytail.type = CurveType::Ponytail;
  ponytail.circle = {
      {0.0, 0.3, -0.05}, {0.03, 0.29, -0.06}, {0.0, 0.28, -0.08}, {-0.03, 0.29, -0.06}};
  ponytail.points = {{0.0, 0.29, -0.1}, {0.0, 0.1, -0.15}};
  HairCurve drawnPonytail;
  drawnPonytail.type = CurveType::Ponytail;
  drawnPonytail.circleStroke = sampleStroke(1.0, 5);
  drawnPonytail.stroke = sampleStroke(2.0, 3);
  HairCurve curl;
  curl.type = CurveType::Curl;
  curl.points = {{0.1, 0.2, 0.0}, {0.12, 0.1, 0.01}};
  doc.curves = {straight, stroked, ponytail, drawnPonytail, curl};
  WispEdit cut;
  cut.type = EditType::Cut;
  cut.wisps = {1, 2, 3};
  cut.stroke = sampleStroke(3.0, 2);
  WispEdit drag;
  drag.type = EditType::Drag;
  drag.wisps = {7};
  drag.node = 12;
  drag.translation = {0.01, -0.02, 0.005};
  WispEdit regenerate;
  regenerate.type = EditType::Regenerate;
  regenerate.wisps = {4, 5};
  regenerate.curves = {straight};
  WispEdit curlEdit;
  curlEdit.type = EditType::Curl;
  curlEdit.wisps = {9};
  curlEdit.enabled = false;
  curlEdit.stroke = sampleStroke(4.0, 6);
  doc.edits = {cut, drag, regenerate, curlEdit};
  return doc;
}

void expectDocumentError(const std::string& json, const std::string& message) {
  const auto result = parseDocument(json);
  ASSERT_FALSE(result.has_value()) << json;
  EXPECT_EQ(result.error().code, ErrorCode::BadDocument);
  EXPECT_EQ(result.error().message, message) << json;
}

/// `{"hairflow": 1, <body>}`.
std::string withVersion(const std::string& body) { return "{\"hairflow\": 1, " + body + "}"; }

std::string readText(const fs::path& path) {
  std::ifstream stream(path, std::ios::binary);
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

bool hasTempFile(const fs::path& directory) {
  for (const auto& entry : fs::directory_iterator(directory)) {
    if (entry.path().filename().string().find(".tmp-") != std::string::npos) return true;
  }
  return false;
}

/// A fresh folder under the system temp directory, removed afterwards.
class DocumentIoFiles : public ::testing::Test {
 protected:
  const test::TempDir temp_;  // a fresh folder named after the test, removed afterwards
  const fs::path dir_ = temp_.path();
};

// === Round trips

TEST(DocumentIo, FormatThenParseGivesTheSameDocument) {
  const HairstyleDocument doc = fullDocument();
  const auto parsed = parseDocument(formatDocument(doc));
  ASSERT_TRUE(parsed.has_value()) << parsed.error().message;
  EXPECT_EQ(*parsed, doc);
  // Formatting is stable: a second round gives the same text.
  EXPECT_EQ(formatDocument(*parsed), formatDocument(doc));
}

TEST(DocumentIo, DefaultDocumentRoundTripsAndWritesEveryKey) {
  const std::string text = formatDocument(HairstyleDocument{});
  for (const char* key :
       {"\"hairflow\": 1", "\"head\"", "\"mesh\": \"\"", "\"scale\": 1.0", "\"scalp\"",
        "\"hairline\"", "\"crown_depth\"", "\"forehead_depth\"", "\"face_normal_z\"", "\"grid\"",
        "\"cell\": 0.008", "\"padding\"", "\"field\"", "\"sigma\": 0.985",
        "\"sampling\": \"idw\"", "\"tie_offset\"", "\"growth\"", "\"step\"", "\"stop\"",
        "\"max_nodes\": 120", "\"wisps\"", "\"count\": 100", "\"strands\": 100", "\"density\"",
        "\"length_spread\": 10", "\"deviation\"", "\"twist\"", "\"seed\": 1", "\"curves\": []",
        "\"edits\": []"}) {
    EXPECT_NE(text.find(key), std::string::npos) << key << " missing from\n" << text;
  }
  const auto parsed = parseDocument(text);
  ASSERT_TRUE(parsed.has_value()) << parsed.error().message;
  EXPECT_EQ(*parsed, HairstyleDocument{});
}

TEST(DocumentIo, FormatKeepsEachPointOnOneLine) {
  const std::string text = formatDocument(fullDocument());
  EXPECT_NE(text.find("\n        [0.01, 0.3, 0.02],\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\"position\": [0.31, 0.42, 1.1]"), std::string::npos) << text;
  EXPECT_EQ(text.substr(0, 18), "{\n  \"hairflow\": 1,");
  EXPECT_EQ(text.back(), '\n');
}

TEST(DocumentIo, StrokeAndCircleStrokeAreWrittenInsteadOfPoints) {
  const std::string text = formatDocument(fullDocument());
  EXPECT_NE(text.find("\"circle_stroke\""), std::string::npos);
  EXPECT_NE(text.find("\"stroke\""), std::string::npos);
  EXPECT_NE(text.find("\"view_angle\": 27.5"), std::string::npos);
  EXPECT_NE(text.find("\"type\": \"ponytail\""), std::string::npos);
  EXPECT_NE(text.find("\"type\": \"curl\""), std::string::npos);
}

TEST_F(DocumentIoFiles, WriteThenReadGivesTheSameDocument) {
  const HairstyleDocument doc = fullDocument();
  const fs::path path = dir_ / "style.json";
  const auto written = writeDocument(doc, path);
  ASSERT_TRUE(written.has_value()) << written.error().message;
  EXPECT_EQ(readText(path), formatDocument(doc));
  const auto read = readDocument(path);
  ASSERT_TRUE(read.has_value()) << read.error().message;
  EXPECT_EQ(*read, doc);
  EXPECT_FALSE(hasTempFile(dir_));
}

// === Defaults and alternatives

TEST(DocumentIo, MissingKeysTakeTheirDefaults) {
  const auto minimal = parseDocument("{\"hairflow\": 1}");
  ASSERT_TRUE(minimal.has_value()) << minimal.error().message;
  EXPECT_EQ(*minimal, HairstyleDocument{});

  const auto partial = parseDocument(withVersion(
      R"("grid": {"cell": 0.01}, "head": {"scalp": {"hairline": {"crown_depth": 0.2}}},
         "wisps": {"twist": 30}, "curves": [{"points": [[0, 0, 0], [1, 1, 1]]}])"));
  ASSERT_TRUE(partial.has_value()) << partial.error().message;
  HairstyleDocument expected;
  expected.grid.cell = 0.01;
  expected.head.scalp.rule.crownDepth = 0.2;
  expected.wisps.twist = 30.0;
  HairCurve curve;  // "type" defaults to straight
  curve.points = {{0, 0, 0}, {1, 1, 1}};
  expected.curves = {curve};
  EXPECT_EQ(*partial, expected);
}

TEST(DocumentIo, DeviationLineIsStoredAsTwoKnots) {
  const auto doc = parseDocument(withVersion(R"("wisps": {"deviation": {"a": 2, "b": 0.5}})"));
  ASSERT_TRUE(doc.has_value()) << doc.error().message;
  const std::vector<Eigen::Vector2d> expected{{0.0, 0.5}, {1.0, 2.5}};
  EXPECT_EQ(doc->wisps.deviation, expected);
}

TEST(DocumentIo, IntegralFloatsAreAcceptedAsIntegers) {
  const auto doc = parseDocument(withVersion(R"("wisps": {"count": 12.0}, "seed": 7.0)"));
  ASSERT_TRUE(doc.has_value()) << doc.error().message;
  EXPECT_EQ(doc->wisps.count, 12);
  EXPECT_EQ(doc->seed, 7U);
}

TEST(DocumentIo, EditsRoundTripAndBadEditsNameTheirKey) {
  const auto doc = parseDocument(withVersion(
      R"("edits": [{"type": "drag", "wisps": [3, 4], "node": 5, "translation": [0.01, 0, 0]},
                   {"type": "cut", "wisps": [1], "enabled": false,
                    "stroke": {"points": [[10, 10], [200, 20]]}}])"));
  ASSERT_TRUE(doc.has_value()) << doc.error().message;
  ASSERT_EQ(doc->edits.size(), 2U);
  EXPECT_EQ(doc->edits[0].type, EditType::Drag);
  EXPECT_EQ(doc->edits[0].wisps, (std::vector<std::int32_t>{3, 4}));
  EXPECT_EQ(doc->edits[0].node, 5);
  EXPECT_FALSE(doc->edits[1].enabled);
  const auto again = parseDocument(formatDocument(*doc));
  ASSERT_TRUE(again.has_value()) << again.error().message;
  EXPECT_EQ(again->edits, doc->edits);
  expectDocumentError(withVersion(R"("edits": [{"type": "snip", "wisps": [1]}])"),
                      "edits[0].type: unknown edit type \"snip\" (expected cut, curl, drag or regenerate)");
  expectDocumentError(withVersion(R"("edits": [{"type": "cut", "wisps": [1]}])"),
                      "edits[0]: a cut edit needs a \"stroke\"");
  expectDocumentError(withVersion(R"("edits": [{"type": "drag", "wisps": [1], "node": 2}])"),
                      "edits[0]: a drag edit needs \"node\" and \"translation\"");
  expectDocumentError(withVersion(R"("edits": [{"type": "regenerate", "wisps": [-1], "curves": []}])"),
                      "edits[0].wisps[0]: must be in [0, 100000], got -1");
}

TEST(DocumentIo, EditRootsAndGrabRoundTripAndBadOnesNameTheirKey) {
  const auto doc = parseDocument(withVersion(
      R"("edits": [{"type": "drag", "wisps": [3, 4], "roots": [[0.01, 0.2, -0.05], [0.02, 0.21, -0.04]],
                    "node": 5, "grab": 0.25, "translation": [0.01, 0, 0]},
                   {"type": "cut", "wisps": [1], "stroke": {"points": [[10, 10], [200, 20]]}}])"));
  ASSERT_TRUE(doc.has_value()) << doc.error().message;
  const std::vector<Eigen::Vector3d> roots{{0.01, 0.2, -0.05}, {0.02, 0.21, -0.04}};
  EXPECT_EQ(doc->edits[0].roots, roots);
  EXPECT_EQ(doc->edits[0].grab, 0.25);
  EXPECT_TRUE(doc->edits[1].roots.empty());  // an old edit: indices alone
  EXPECT_LT(doc->edits[1].grab, 0.0);
  const std::string text = formatDocument(*doc);
  EXPECT_NE(text.find("\"roots\":[[0.01,0.2,-0.05],[0.02,0.21,-0.04]]"), std::string::npos) << text;
  const auto again = parseDocument(text);
  ASSERT_TRUE(again.has_value()) << again.error().message;
  EXPECT_EQ(again->edits, doc->edits);
  // A drag with a fraction and no node index reads.
  EXPECT_TRUE(parseDocument(withVersion(R"("edits": [{"type": "drag", "wisps": [1], "grab": 1, "translation": [0, 0, 0]}])"))
                  .has_value());

  expectDocumentError(withVersion(R"("edits": [{"type": "cut", "wisps": [1, 2], "roots": [[0, 0.2, 0]],
                                                "stroke": {"points": [[10, 10], [200, 20]]}}])"),
                      "edits[0].roots: needs one [x, y, z] root per wisp (2 wisps, 1 roots)");
  expectDocumentError(withVersion(R"("edits": [{"type": "cut", "wisps": [1], "roots": [[0, 0.2]],
                                                "stroke": {"points": [[10, 10], [200, 20]]}}])"),
                      "edits[0].roots[0]: expected [x, y, z], got an array of 2");
  expectDocumentError(withVersion(R"("edits": [{"type": "cut", "wisps": [1], "roots": [[0, 1e999, 0]],
                                                "stroke": {"points": [[10, 10], [200, 20]]}}])"),
                      "document: JSON parse error: number overflow parsing '1e999'");
  expectDocumentError(withVersion(R"("edits": [{"type": "cut", "wisps": [1], "roots": [[0, 5000, 0]],
                                                "stroke": {"points": [[10, 10], [200, 20]]}}])"),
                      "edits[0].roots[0][1]: must be in [-1000, 1000], got 5000");
  expectDocumentError(withVersion(R"("edits": [{"type": "cut", "wisps": [1], "roots": {"x": 1},
                                                "stroke": {"points": [[10, 10], [200, 20]]}}])"),
                      "edits[0].roots: expected an array, got object");
  expectDocumentError(withVersion(R"("edits": [{"type": "drag", "wisps": [1], "grab": 2, "translation": [0, 0, 0]}])"),
                      "edits[0].grab: must be in [0, 1], got 2");
  expectDocumentError(withVersion(R"("edits": [{"type": "cut", "wisps": [1], "grab": 0.5,
                                                "stroke": {"points": [[10, 10], [200, 20]]}}])"),
                      "edits[0]: only a drag edit takes \"node\", \"grab\" and \"translation\"");
  // A NaN root built in code is refused by validation, naming it.
  HairstyleDocument bad;
  WispEdit edit;
  edit.wisps = {0};
  edit.roots = {Eigen::Vector3d(0.0, std::nan(""), 0.0)};
  bad.edits = {edit};
  const auto valid = validateDocument(bad);
  ASSERT_FALSE(valid.has_value());
  EXPECT_EQ(valid.error().message, "edits[0].roots[0]: coordinates must be in [-1000, 1000] m");
}

// === Errors name the key path

TEST(DocumentIo, UnknownKeyIsAnError) {
  expectDocumentError(withVersion(R"("grid": {"cel": 0.01})"), "grid.cel: unknown key");
  expectDocumentError(withVersion(R"("colour": "red")"), "colour: unknown key");
  expectDocumentError(withVersion(R"("curves": [{"points": [[0,0,0],[1,1,1]]}, {"pionts": []}])"),
                      "curves[1].pionts: unknown key");
  expectDocumentError(
      withVersion(R"("curves": [{"stroke": {"camera": {"fov": 30}, "points": [[0,0],[1,1]]}}])"),
      "curves[0].stroke.camera.fov: unknown key");
  expectDocumentError(withVersion(R"("head": {"scalp": {"hairline": {"crown": 1}}})"),
                      "head.scalp.hairline.crown: unknown key");
}

TEST(DocumentIo, WrongTypeIsAnError) {
  expectDocumentError(withVersion(R"("grid": {"cell": "0.01"})"),
                      "grid.cell: expected a number, got string");
  expectDocumentError(withVersion(R"("grid": 3)"), "grid: expected an object, got number");
  expectDocumentError(withVersion(R"("wisps": {"count": 2.5})"),
                      "wisps.count: expected an integer, got 2.5");
  expectDocumentError(withVersion(R"("growth": {"max_nodes": true})"),
                      "growth.max_nodes: expected an integer, got boolean");
  expectDocumentError(withVersion(R"("head": {"mesh": 3})"),
                      "head.mesh: expected a string, got number");
  expectDocumentError(withVersion(R"("curves": {})"), "curves: expected an array, got object");
  expectDocumentError(withVersion(R"("field": {"sampling": 1})"),
                      "field.sampling: expected a string, got number");
  expectDocumentError(withVersion(R"("curves": [{"points": [[0,0,0],[1,1],[2,2,2]]}])"),
                      "curves[0].points[1]: expected [x, y, z], got an array of 2");
  expectDocumentError(withVersion(R"("curves": [{"points": [[0,0,0],[1,1,1],[2,2,2],[3,3,3],
                      [4,4,4],[5,"5",5]]}, {}])"),
                      "curves[0].points[5][1]: expected a number, got string");
  expectDocumentError(withVersion(R"("wisps": {"deviation": [[0, 1], [1, 2, 3]]})"),
                      "wisps.deviation[1]: expected [s, d], got an array of 3");
  expectDocumentError(
      withVersion(R"("curves": [{"stroke": {"points": [[0,0],[1,null]]}}])"),
      "curves[0].stroke.points[1][1]: expected a number, got null");
  expectDocumentError("[1, 2]", "document: expected an object, got array");
}

TEST(DocumentIo, OutOfRangeIsAnError) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"("grid": {"cell": 0})", "grid.cell: must be > 0, got 0"},
      {R"("grid": {"padding": -0.5})", "grid.padding: must be >= 0, got -0.5"},
      {R"("field": {"sigma": 0})", "field.sigma: must be in (0, 1], got 0"},
      {R"("field": {"sigma": 1.5})", "field.sigma: must be in (0, 1], got 1.5"},
      {R"("field": {"tie_offset": -1})", "field.tie_offset: must be in [0, 1], got -1"},
      {R"("growth": {"step": -0.001})", "growth.step: must be >= 1e-05, got -0.001"},
      {R"("growth": {"stop": -1})", "growth.stop: must be in [0, 1], got -1"},
      {R"("growth": {"max_nodes": 0})", "growth.max_nodes: must be in [1, 100000], got 0"},
      {R"("growth": {"max_nodes": 100001})",
       "growth.max_nodes: must be in [1, 100000], got 100001"},
      {R"("wisps": {"count": 0})", "wisps.count: must be in [1, 100000], got 0"},
      {R"("wisps": {"strands": 1e6})", "wisps.strands: must be in [1, 100000], got 1000000.0"},
      {R"("wisps": {"density": 0})", "wisps.density: must be in (0, 1], got 0"},
      {R"("wisps": {"density": 1.01})", "wisps.density: must be in (0, 1], got 1.01"},
      {R"("wisps": {"length_spread": -1})", "wisps.length_spread: must be >= 0, got -1"},
      {R"("wisps": {"deviation": []})", "wisps.deviation: needs at least one [s, d] knot"},
      {R"("wisps": {"deviation": [[0, 1], [1.5, 2]]})",
       "wisps.deviation[1]: s = 1.5 is outside [0, 1]"},
      {R"("wisps": {"deviation": [[0, 1], [0.5, 2], [0.5, 3]]})",
       "wisps.deviation[2]: s = 0.5 must be greater than the previous knot's s = 0.5"},
      {R"("wisps": {"deviation": [[0, -1]]})", "wisps.deviation[0]: d = -1 must be in [0, 100]"},
      {R"("wisps": {"deviation": {"a": -2, "b": 1}})",
       "wisps.deviation: d(1) = a + b must be in [0, 100], got -1"},
      {R"("seed": -1)", "seed: must be >= 0, got -1"},
      {R"("head": {"scale": 0})", "head.scale: must be > 0, got 0"},
      {R"("curves": [{"stroke": {"camera": {"view_angle": 180}, "points": [[0,0],[1,1]]}}])",
       "curves[0].stroke.camera.view_angle: must be in (0, 180), got 180"},
      {R"("curves": [{"stroke": {"camera": {"width": 0}, "points": [[0,0],[1,1]]}}])",
       "curves[0].stroke.camera.width: must be >= 1, got 0"},
      {R"("curves": [{"stroke": {"camera": {"height": -600}, "points": [[0,0],[1,1]]}}])",
       "curves[0].stroke.camera.height: must be >= 1, got -600"},
  };
  for (const auto& [body, message] : cases) expectDocumentError(withVersion(body), message);
}

TEST(DocumentIo, NonFiniteNumberIsAnError) {
  const auto result = parseDocument(withVersion(R"("grid": {"cell": 1e999})"));
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().code, ErrorCode::BadDocument);
  EXPECT_EQ(result.error().message.rfind("document: JSON parse error", 0), 0U)
      << result.error().message;
}

TEST(DocumentIo, BadCurveTypeIsAnError) {
  expectDocumentError(withVersion(R"("curves": [{"type": "wavy", "points": [[0,0,0],[1,1,1]]}])"),
                      "curves[0].type: unknown curve type \"wavy\" (expected straight, ponytail "
                      "or curl)");
  expectDocumentError(withVersion(R"("field": {"sampling": "cubic"})"),
                      "field.sampling: unknown sampling \"cubic\" (expected idw or trilinear)");
  expectDocumentError(withVersion(R"("field": {"method": "poisson"})"),
                      "field.method: unknown method \"poisson\" (expected propagation or laplace)");
  expectDocumentError(withVersion(R"("field": {"method": 1})"), "field.method: expected a string, got number");
}

TEST(DocumentIo, FieldMethodDefaultsToPropagationAndRoundTrips) {
  const auto absent = parseDocument(withVersion(R"("field": {"sigma": 0.9})"));
  ASSERT_TRUE(absent.has_value()) << absent.error().message;
  EXPECT_EQ(absent->field.method, FieldMethod::Propagation);
  const auto laplace = parseDocument(withVersion(R"("field": {"method": "laplace"})"));
  ASSERT_TRUE(laplace.has_value()) << laplace.error().message;
  EXPECT_EQ(laplace->field.method, FieldMethod::Laplace);
  for (const FieldMethod method : {FieldMethod::Propagation, FieldMethod::Laplace}) {
    HairstyleDocument doc;
    doc.field.method = method;
    const std::string text = formatDocument(doc);
    const auto json = nlohmann::json::parse(text);
    EXPECT_EQ(json["field"]["method"], method == FieldMethod::Laplace ? "laplace" : "propagation");
    const auto back = parseDocument(text);
    ASSERT_TRUE(back.has_value()) << back.error().message;
    EXPECT_EQ(back->field.method, method);
  }
}

TEST(DocumentIo, MissingOrDoubledCurvePointsAreErrors) {
  const std::string line = R"([[0,0,0],[1,1,1]])";
  const std::string ring = R"([[0,0,0],[1,0,0],[0,1,0]])";
  const std::string stroke = R"({"points": [[0,0],[1,1],[2,0]]})";
  expectDocumentError(
      withVersion(R"("curves": [{"points": )" + line + R"(}, {"type": "straight"}])"),
      "curves[1]: a straight curve needs \"points\" or \"stroke\"");
  expectDocumentError(withVersion(R"("curves": [{"type": "curl"}])"),
                      "curves[0]: a curl curve needs \"points\" or \"stroke\"");
  expectDocumentError(withVersion(R"("curves": [{"points": )" + line + R"(, "stroke": )" +
                                  stroke + "}]"),
                      "curves[0]: give \"points\" or \"stroke\", not both");
  expectDocumentError(withVersion(R"("curves": [{"type": "ponytail", "points": )" + line + "}]"),
                      "curves[0]: a ponytail curve needs \"circle\" or \"circle_stroke\"");
  expectDocumentError(withVersion(R"("curves": [{"type": "ponytail", "circle": )" + ring + "}]"),
                      "curves[0]: a ponytail curve needs \"points\" or \"stroke\"");
  expectDocumentError(withVersion(R"("curves": [{"type": "ponytail", "circle": )" + ring +
                                  R"(, "circle_stroke": )" + stroke + R"(, "points": )" + line +
                                  "}]"),
                      "curves[0]: give \"circle\" or \"circle_stroke\", not both");
  expectDocumentError(withVersion(R"("curves": [{"points": [[0,0,0]]}])"),
                      "curves[0].points: needs at least 2 points, got 1");
  expectDocumentError(withVersion(R"("curves": [{"type": "ponytail", "circle": [[0,0,0],[1,1,1]],
                                  "points": )" + line + "}]"),
                      "curves[0].circle: needs at least 3 points, got 2");
  expectDocumentError(withVersion(R"("curves": [{"type": "ponytail", "circle_stroke":
                                  {"points": [[0,0],[1,1]]}, "points": )" + line + "}]"),
                      "curves[0].circle_stroke.points: needs at least 3 points, got 2");
  expectDocumentError(withVersion(R"("curves": [{"stroke": {"camera": {}}}])"),
                      "curves[0].stroke: a stroke needs \"points\"");
  expectDocumentError(withVersion(R"("curves": [{"circle": )" + ring + R"(, "points": )" + line +
                                  "}]"),
                      "curves[0].circle: only a ponytail curve has a circle");
}

TEST(DocumentIo, DegenerateCameraIsAnError) {
  expectDocumentError(
      withVersion(R"("curves": [{"stroke": {"camera": {"position": [0, 0, 0],
                  "focal_point": [0, 0, 0]}, "points": [[0,0],[1,1]]}}])"),
      "curves[0].stroke.camera: position and focal_point coincide");
  expectDocumentError(
      withVersion(R"("curves": [{"stroke": {"camera": {"view_up": [0, 0, 0]},
                  "points": [[0,0],[1,1]]}}])"),
      "curves[0].stroke.camera.view_up: is zero");
}

TEST(DocumentIo, VersionIsRequiredAndNotNewer) {
  expectDocumentError("{\"hairflow\": 2}",
                      "hairflow: document version 2 is newer than this HairFlow (1)");
  // The version is checked before unknown keys a newer HairFlow might have added.
  expectDocumentError("{\"hairflow\": 3, \"braids\": []}",
                      "hairflow: document version 3 is newer than this HairFlow (1)");
  expectDocumentError("{\"hairflow\": 0}",
                      "hairflow: unsupported document version 0 (expected 1)");
  expectDocumentError("{\"hairflow\": \"1\"}", "hairflow: expected an integer, got string");
  expectDocumentError("{\"grid\": {}}",
                      "hairflow: missing (a HairFlow document starts with \"hairflow\": 1)");
}

TEST(DocumentIo, JsonSyntaxErrorGivesTheByte) {
  // The stray comma is byte 15 (0-based 14); the parser reports the byte it stopped at, "}".
  const auto result = parseDocument("{\"hairflow\": 1,}");
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().code, ErrorCode::BadDocument);
  EXPECT_EQ(result.error().message.rfind("document: JSON parse error at byte 16: ", 0), 0U)
      << result.error().message;
  const auto empty = parseDocument("");
  ASSERT_FALSE(empty.has_value());
  EXPECT_EQ(empty.error().message.rfind("document: JSON parse error at byte ", 0), 0U)
      << empty.error().message;
}

TEST_F(DocumentIoFiles, ReadingAMissingFileIsFileNotFound) {
  const fs::path path = dir_ / "missing.json";
  const auto result = readDocument(path);
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().code, ErrorCode::FileNotFound);
  EXPECT_EQ(result.error().message.rfind(path.string() + ": cannot open", 0), 0U)
      << result.error().message;
  const auto folder = readDocument(dir_);
  ASSERT_FALSE(folder.has_value());
  EXPECT_EQ(folder.error().code, ErrorCode::FileNotFound);
}

TEST_F(DocumentIoFiles, ReadingABadFileReportsTheKeyPath) {
  const fs::path path = dir_ / "bad.json";
  std::ofstream(path) << withVersion(R"("grid": {"cell": "big"})");
  const auto result = readDocument(path);
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().code, ErrorCode::BadDocument);
  EXPECT_EQ(result.error().message, "grid.cell: expected a number, got string");
}

// === Atomic writes

TEST_F(DocumentIoFiles, AtomicWriteReplacesTheFile) {
  const fs::path path = dir_ / "out.txt";
  std::ofstream(path) << "old contents that are longer than the new ones";
  const auto result = writeFileAtomically(path, "new");
  ASSERT_TRUE(result.has_value()) << result.error().message;
  EXPECT_EQ(readText(path), "new");
  EXPECT_FALSE(hasTempFile(dir_));
}

TEST_F(DocumentIoFiles, AtomicWriteKeepsTheOldFileWhenTheFolderIsNotWritable) {
  const fs::path path = dir_ / "out.txt";
  std::ofstream(path) << "old";
  fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec);
  if (std::ofstream(dir_ / "probe")) {
    GTEST_SKIP() << "running with permission to write into read-only folders (root)";
  }
  const auto result = writeFileAtomically(path, "new");
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().code, ErrorCode::WriteFailed);
  EXPECT_EQ(result.error().message.rfind(path.string() + ": ", 0), 0U) << result.error().message;
  EXPECT_EQ(readText(path), "old");
  EXPECT_FALSE(hasTempFile(dir_));
}

// A write that fails part-way (here the file-size limit, which binds root too, so this runs in
// CI) reports the failure, keeps the old file whole and leaves no temporary file behind.
TEST_F(DocumentIoFiles, AtomicWriteKeepsTheOldFileWhenTheWriteFailsPartWay) {
  const fs::path path = dir_ / "out.json";
  std::ofstream(path) << "old";
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto previousHandler = std::signal(SIGXFSZ, SIG_IGN);  // EFBIG instead of the signal
  rlimit small = saved;
  small.rlim_cur = 1024;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const auto result = writeFileAtomically(path, std::string(64 * 1024, 'x'));
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previousHandler);
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().code, ErrorCode::WriteFailed);
  EXPECT_EQ(result.error().message.rfind(path.string() + ": write failed: ", 0), 0U)
      << result.error().message;
  EXPECT_EQ(readText(path), "old");
  EXPECT_FALSE(hasTempFile(dir_));
}

TEST_F(DocumentIoFiles, AtomicWriteRefusesToReplaceAFolder) {
  const fs::path path = dir_ / "folder";
  fs::create_directories(path);
  std::ofstream(path / "kept.txt") << "kept";
  const auto result = writeFileAtomically(path, "new");
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().code, ErrorCode::WriteFailed);
  EXPECT_EQ(result.error().message, path.string() + ": is a directory");
  EXPECT_TRUE(fs::is_directory(path));
  EXPECT_EQ(readText(path / "kept.txt"), "kept");
  EXPECT_FALSE(hasTempFile(dir_));
}

TEST_F(DocumentIoFiles, AtomicWriteFailsWhenTheFolderIsMissing) {
  const fs::path path = dir_ / "no" / "such" / "out.txt";
  const auto result = writeFileAtomically(path, "new");
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().code, ErrorCode::WriteFailed);
  EXPECT_EQ(result.error().message.rfind(path.string() + ": ", 0), 0U) << result.error().message;
  EXPECT_FALSE(fs::exists(path));
}

// === Issue 8, section 6: every bad value is refused in one line naming its key

TEST(DocumentIo, HangAndNonFiniteExtremeValuesAreRefusedNamingTheKey) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      // hang: members 1e300 times their offset away
      {R"("wisps": {"deviation": [[0, 1], [1, 1e300]]})", "wisps.deviation[1]: d = 1e+300 must be in [0, 100]"},
      {R"("wisps": {"deviation": {"a": 1e300, "b": 1}})", "wisps.deviation.a: must be in [-100, 100], got 1e+300"},
      {R"("wisps": {"deviation": {"a": 60, "b": 60}})", "wisps.deviation: d(1) = a + b must be in [0, 100], got 120"},
      // non-finite output: cos and sin of an infinite angle, nodes at 1e50 m
      {R"("wisps": {"twist": 1e308})", "wisps.twist: must be in [-3600, 3600], got 1e+308"},
      {R"("edits": [{"type": "drag", "wisps": [0], "node": 3, "translation": [1e50, 0, 0]}])",
       "edits[0].translation[0]: must be in [-1000, 1000], got 1e+50"},
      {R"("edits": [{"type": "drag", "wisps": [0], "node": 3, "translation": [0, 20, 0]}])",
       "edits[0].translation: must be at most 10 m long, got 20 m"},
      // non-finite output: a step so small that successive nodes coincide
      {R"("growth": {"step": 1e-300})", "growth.step: must be >= 1e-05, got 1e-300"},
      // non-finite output: constraint magnitudes of 1e300 overflow the field's floats
      {R"("growth": {"stop": 1e300})", "growth.stop: must be in [0, 1], got 1e+300"},
      // memory: a tie point a million metres out makes a tail of 250 million samples
      {R"("field": {"tie_offset": 1e6})", "field.tie_offset: must be in [0, 1], got 1000000.0"},
      // undefined behaviour: curves far from the head
      {R"("curves": [{"points": [[0, 0, 0], [1e300, 0, 0]]}])", "curves[0].points[1][0]: must be in [-1000, 1000], got 1e+300"},
      {R"("curves": [{"stroke": {"points": [[0, 0], [1e300, 0]]}}])",
       "curves[0].stroke.points[1][0]: must be in [-1e+07, 1e+07], got 1e+300"},
      {R"("curves": [{"stroke": {"camera": {"position": [0, 0, 1e300]}, "points": [[0, 0], [1, 0]]}}])",
       "curves[0].stroke.camera.position[2]: must be in [-1000, 1000], got 1e+300"},
  };
  for (const auto& [body, message] : cases) expectDocumentError(withVersion(body), message);
}

TEST(DocumentIo, HangLongArraysAreRefusedNamingTheKey) {
  std::string curves = "[";
  for (int i = 0; i < 1001; ++i) curves += std::string(i ? "," : "") + R"({"points": [[0, 0.3, 0], [0, 0.2, 0.1]]})";
  curves += "]";
  expectDocumentError(withVersion("\"curves\": " + curves), "curves: at most 1000 curves, got 1001");
  std::string points = "[";
  for (int i = 0; i < 100001; ++i) points += std::string(i ? "," : "") + "[0, 0, 0]";
  points += "]";
  expectDocumentError(withVersion(R"("curves": [{"points": )" + points + "}]"),
                      "curves[0].points: at most 100000 points, got 100001");
}

TEST(DocumentIo, MessageNewlineInAKeyOrValueStaysOnOneLine) {
  // A newline, other control characters and Unicode's line separators are printed escaped.
  expectDocumentError(withVersion(R"("grid": {"ce\nll": 1})"), R"(grid.ce\nll: unknown key)");
  expectDocumentError(withVersion(R"("a\u0001\u2028b": 1)"), R"(a\x01\u2028b: unknown key)");
  expectDocumentError(withVersion(R"("curves": [{"type": "x\u2029y\r"}])"),
                      R"(curves[0].type: unknown curve type "x\u2029y\r" (expected straight, ponytail or curl))");
  const auto parse = parseDocument("{\"hairflow\": 1, \"seed\": \xe2\x80\xa8}");
  ASSERT_FALSE(parse.has_value());
  EXPECT_EQ(parse.error().message.find("\xe2\x80\xa8"), std::string::npos) << parse.error().message;
  const auto missing = readDocument("no\nsuch\ndocument.json");
  ASSERT_FALSE(missing.has_value());
  EXPECT_EQ(missing.error().message, R"(no\nsuch\ndocument.json: cannot open (no such file))");
}

}  // namespace
}  // namespace hf
