// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/document/parameters.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "hf/constraints/constraint_set.h"
#include "hf/document/hairstyle_document.h"
#include "hf/field/vector_field.h"
#include "hf/io/document_io.h"
#include "hf/strands/growth.h"
#include "hf/strands/members.h"
#include "hf/strands/wisp_regions.h"

namespace hf {
namespace {

std::vector<const Parameter*> everyParameter() {
  std::vector<const Parameter*> out;
  for (const ParameterSection& section : kParameterSections) {
    for (const Parameter* p : section.parameters) out.push_back(p);
  }
  return out;
}

bool isNumeric(const Parameter& p) {
  return p.type == ParameterType::Number || p.type == ParameterType::Integer;
}

// === The table itself

TEST(Parameters, KeysAreUniqueAndStartWithTheirSection) {
  std::map<std::string_view, int> seen;
  for (const ParameterSection& section : kParameterSections) {
    for (const Parameter* p : section.parameters) {
      EXPECT_EQ(p->key.substr(0, section.name.size()), section.name) << p->key;
      EXPECT_EQ(findParameter(p->key), p);
      EXPECT_EQ(++seen[p->key], 1) << p->key;
      EXPECT_FALSE(p->meaning.empty()) << p->key;
      EXPECT_NE(p->meaning.back(), '.') << p->key;
    }
  }
  EXPECT_EQ(seen.size(), 22U);
  EXPECT_EQ(findParameter("grid.cel"), nullptr);
}

TEST(Parameters, EveryDefaultIsInItsRange) {
  for (const Parameter* p : everyParameter()) {
    if (isNumeric(*p)) {
      EXPECT_TRUE(p->range.contains(p->defaultValue)) << p->key;
    }
  }
}

TEST(Parameters, BoundsReadAsTheReferenceAndMessagesWriteThem) {
  EXPECT_EQ(params::kPositive.text(), "> 0");
  EXPECT_EQ(params::kNonNegative.text(), ">= 0");
  EXPECT_EQ(params::kUnitOpenClosed.text(), "(0, 1]");
  EXPECT_EQ(params::kUnitOpenClosed.describe(), "in (0, 1]");
  EXPECT_EQ(params::kPositive.describe(), "> 0");
  EXPECT_EQ(params::kGrowthStep.range.text(), ">= 1e-05");
  EXPECT_EQ(Bound{}.text(), "any");
  EXPECT_EQ(rangeText(params::kWispCount), "[1, 100000]");
  EXPECT_EQ(rangeText(params::kLengthSpread), ">= 0");
  EXPECT_FALSE(params::kPositive.contains(0.0));
  EXPECT_TRUE(params::kNonNegative.contains(0.0));
  EXPECT_FALSE(params::kPositive.contains(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_EQ(params::kGridCell.range.scaled(1000.0).text(), "> 0");
  EXPECT_EQ(params::kTieOffset.range.scaled(1000.0).text(), "[0, 1000]");
  EXPECT_EQ(rangeText(params::kFieldSampling), "idw or trilinear");
  EXPECT_EQ(rangeText(params::kFieldMethod), "propagation or laplace");
  EXPECT_EQ(rangeText(params::kDeviation), "s in [0, 1], d in [0, 100]");
}

// === Defaults: the document and the Options structs take them from the table

TEST(Parameters, DocumentDefaultsAreTheTables) {
  const HairstyleDocument d;
  for (const Parameter* p : everyParameter()) {
    if (isNumeric(*p)) {
      EXPECT_EQ(parameterNumber(d, *p), p->defaultValue) << p->key;
    }
  }
  EXPECT_EQ(d.head.mesh, params::kHeadMesh.defaultText);
  EXPECT_EQ(d.head.scalp.mesh, params::kScalpMesh.defaultText);
  EXPECT_EQ(kSamplingNames[static_cast<std::size_t>(d.field.sampling)], params::kFieldSampling.defaultText);
  EXPECT_EQ(kFieldMethodNames[static_cast<std::size_t>(d.field.method)], params::kFieldMethod.defaultText);
  for (const Parameter* p : everyParameter()) {
    if (p->type == ParameterType::Choice) {
      EXPECT_EQ(p->choices[choiceIndex(d, *p)], p->defaultText) << p->key;
    }
  }
  EXPECT_EQ(static_cast<double>(d.seed), params::kSeed.defaultValue);
  ASSERT_EQ(d.wisps.deviation.size(), kDefaultDeviation.size());
  for (std::size_t i = 0; i < kDefaultDeviation.size(); ++i) {
    EXPECT_EQ(d.wisps.deviation[i], Eigen::Vector2d(kDefaultDeviation[i][0], kDefaultDeviation[i][1]));
  }
}

TEST(Parameters, OptionsDefaultsAreTheDocuments) {
  const HairstyleDocument d;
  EXPECT_EQ(FieldOptions{}.sigma, d.field.sigma);
  EXPECT_EQ(GrowOptions{}.step, d.growth.step);
  EXPECT_EQ(GrowOptions{}.stop, d.growth.stop);
  EXPECT_EQ(GrowOptions{}.maxNodes, d.growth.maxNodes);
  EXPECT_EQ(MemberOptions{}.lengthSpread, d.wisps.lengthSpread);
  EXPECT_EQ(MemberOptions{}.deviation, d.wisps.deviation);
  EXPECT_EQ(MemberOptions{}.twistDegrees, d.wisps.twist);
  EXPECT_EQ(MemberOptions{}.seed, d.seed);
  EXPECT_EQ(RegionOptions{}.count, d.wisps.count);
  EXPECT_EQ(RegionOptions{}.membersPerWisp, d.wisps.strands - 1);
  EXPECT_EQ(RegionOptions{}.seed, d.seed);
  EXPECT_EQ(ConstraintOptions{}.endMagnitude, d.growth.stop);
}

// === Parsing and validation derive from the table

/// `{"hairflow": 1, "<section>": {"<name>": value}}` for a parameter's key path.
std::string documentWith(const Parameter& p, const std::string& value) {
  std::string json = value;
  std::string key(p.key);
  for (auto dot = key.rfind('.'); dot != std::string::npos; dot = key.rfind('.')) {
    json = "{\"" + key.substr(dot + 1) + "\": " + json + "}";
    key = key.substr(0, dot);
  }
  return "{\"hairflow\": 1, \"" + key + "\": " + json + "}";
}

TEST(Parameters, ParsingRefusesEachValueJustOutsideItsRangeNamingTheKey) {
  int checked = 0;
  for (const Parameter* p : everyParameter()) {
    if (!isNumeric(*p)) continue;
    for (const double end : {p->range.lo, p->range.hi}) {
      if (std::isinf(end)) continue;
      const bool isLo = end == p->range.lo;
      const bool open = isLo ? p->range.loOpen : p->range.hiOpen;
      const double outside = open ? end : end + (isLo ? -1.0 : 1.0);
      const std::string text = numberText(outside);
      const auto parsed = parseDocument(documentWith(*p, text));
      ASSERT_FALSE(parsed.has_value()) << p->key << " = " << text;
      const std::string ends = rangeText(*p);
      const std::string range = ends[0] == '[' || ends[0] == '(' ? "in " + ends : ends;
      EXPECT_EQ(parsed.error().message, std::string(p->key) + ": must be " + range + ", got " + text);
      // The same value set in code is refused by validateDocument, naming the same key and range.
      HairstyleDocument d;
      setParameterNumber(d, *p, outside);
      const auto valid = validateDocument(d);
      ASSERT_FALSE(valid.has_value()) << p->key;
      EXPECT_EQ(valid.error().message, std::string(p->key) + ": must be " + range + ", got " + text);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 23);
}

TEST(Parameters, ValidationRefusesNonFiniteNumbersNamingTheKey) {
  for (const Parameter* p : everyParameter()) {
    if (p->type != ParameterType::Number) continue;
    HairstyleDocument d;
    setParameterNumber(d, *p, std::numeric_limits<double>::quiet_NaN());
    const auto valid = validateDocument(d);
    ASSERT_FALSE(valid.has_value()) << p->key;
    EXPECT_EQ(valid.error().message.rfind(std::string(p->key) + ": must be ", 0), 0U) << valid.error().message;
  }
}

TEST(Parameters, SameParameterComparesOnlyItsMember) {
  HairstyleDocument a;
  HairstyleDocument b;
  b.grid.cell = 0.01;
  EXPECT_FALSE(sameParameter(a, b, params::kGridCell));
  EXPECT_TRUE(sameParameter(a, b, params::kGridPadding));
  b = a;
  b.field.sampling = Sampling::Trilinear;
  EXPECT_FALSE(sameParameter(a, b, params::kFieldSampling));
  EXPECT_TRUE(sameParameter(a, b, params::kFieldMethod));
  b = a;
  setChoiceIndex(b, params::kFieldMethod, 1);
  EXPECT_EQ(b.field.method, FieldMethod::Laplace);
  EXPECT_EQ(choiceIndex(b, params::kFieldMethod), 1U);
  EXPECT_FALSE(sameParameter(a, b, params::kFieldMethod));
  b = a;
  b.wisps.deviation.back().y() = 3.0;
  EXPECT_FALSE(sameParameter(a, b, params::kDeviation));
  b = a;
  b.head.scalp.mesh = "scalp.obj";
  EXPECT_FALSE(sameParameter(a, b, params::kScalpMesh));
  EXPECT_TRUE(sameParameter(a, b, params::kHeadMesh));
}

// === The document reference (docs/document-format.md) lists the same parameters

/// The cells of a markdown table row, trimmed, with `\|` read as `|`.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
      cell += '|';
      ++i;
    } else if (line[i] == '|') {
      const auto first = cell.find_first_not_of(' ');
      const auto last = cell.find_last_not_of(' ');
      out.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  return out;
}

std::string unquoted(const std::string& cell) {
  return cell.size() >= 2 && cell.front() == '`' && cell.back() == '`' ? cell.substr(1, cell.size() - 2) : cell;
}

/// The default as the table holds it, as JSON.
nlohmann::json tableDefault(const Parameter& p) {
  switch (p.type) {
    case ParameterType::Number: return p.defaultValue;
    case ParameterType::Integer:
    case ParameterType::Seed: return static_cast<std::int64_t>(p.defaultValue);
    case ParameterType::Text:
    case ParameterType::Choice: return std::string(p.defaultText);
    case ParameterType::Knots: {
      nlohmann::json knots = nlohmann::json::array();
      for (const auto& [s, d] : kDefaultDeviation) knots.push_back({s, d});
      return knots;
    }
  }
  return nullptr;
}

TEST(DocumentReference, KeyTablesMatchTheParameterTable) {
  std::ifstream file(HF_DOCS_DIR "/document-format.md");
  ASSERT_TRUE(file) << HF_DOCS_DIR "/document-format.md";
  std::map<std::string, int> rows;
  std::string line;
  while (std::getline(file, line)) {
    if (line.rfind("| `", 0) != 0) continue;
    const std::vector<std::string> row = cells(line);
    const std::string key = unquoted(row[0]);
    const Parameter* p = findParameter(key);
    // Every row that names a section's key is a parameter of the table.
    const bool sectionKey = key.find('.') != std::string::npos && key.rfind("edits", 0) != 0;
    if (p == nullptr) {
      EXPECT_FALSE(sectionKey) << key << ": in docs/document-format.md, not in the parameter table";
      continue;
    }
    ++rows[key];
    ASSERT_EQ(row.size(), 6U) << key << ": expected | key | type | default | range | unit | meaning |";
    EXPECT_EQ(row[1], typeName(p->type)) << key;
    EXPECT_EQ(nlohmann::json::parse(unquoted(row[2])), tableDefault(*p)) << key << ": default " << row[2];
    EXPECT_EQ(row[3], rangeText(*p)) << key;
    EXPECT_EQ(row[4], unitName(p->unit)) << key;
    EXPECT_EQ(row[5].rfind(std::string(p->meaning) + ".", 0), 0U)
        << key << ": the meaning should start with \"" << p->meaning << ".\"";
  }
  for (const Parameter* p : everyParameter()) {
    EXPECT_EQ(rows[std::string(p->key)], 1) << p->key << ": expected once in docs/document-format.md";
  }
}

TEST(DocumentReference, MarkdownCellsReadEscapedBars) {
  EXPECT_EQ(cells("| `a` | b \\| c |  |"), (std::vector<std::string>{"`a`", "b | c", ""}));
}

}  // namespace
}  // namespace hf
