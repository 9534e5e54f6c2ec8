// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/document/parameters.h"

#include <charconv>
#include <cmath>

namespace hf {

std::string numberText(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string Bound::text() const {
  if (std::isinf(lo) && std::isinf(hi)) return "any";
  if (std::isinf(hi)) return std::string(loOpen ? "> " : ">= ") + numberText(lo);
  if (std::isinf(lo)) return std::string(hiOpen ? "< " : "<= ") + numberText(hi);
  return std::string(loOpen ? "(" : "[") + numberText(lo) + ", " + numberText(hi) +
         (hiOpen ? ")" : "]");
}

std::string Bound::describe() const {
  if (std::isinf(hi) || std::isinf(lo)) return text();
  return "in " + text();
}

const Parameter* findParameter(std::string_view key) {
  for (const ParameterSection& section : kParameterSections) {
    for (const Parameter* parameter : section.parameters) {
      if (parameter->key == key) return parameter;
    }
  }
  return nullptr;
}

std::string_view typeName(ParameterType type) {
  switch (type) {
    case ParameterType::Number: return "number";
    case ParameterType::Integer:
    case ParameterType::Seed: return "integer";
    case ParameterType::Text:
    case ParameterType::Choice: return "string";
    case ParameterType::Knots: return "array or object";
  }
  return "number";
}

std::string_view unitName(Unit unit) {
  switch (unit) {
    case Unit::None: return "";
    case Unit::Metres: return "m";
    case Unit::Degrees: return "degrees";
  }
  return "";
}

std::string rangeText(const Parameter& parameter) {
  switch (parameter.type) {
    case ParameterType::Number: return parameter.range.text();
    case ParameterType::Integer: {
      // Integers are written whole ("100000", not "1e+05"); their ends are closed.
      const Bound& r = parameter.range;
      const auto whole = [](double x) { return std::to_string(static_cast<long long>(x)); };
      std::string out = std::isinf(r.hi) ? ">= " : "[";
      out += whole(r.lo);
      if (!std::isinf(r.hi)) out += ", " + whole(r.hi) + "]";
      return out;
    }
    case ParameterType::Seed: return "[0, 2^64 − 1]";
    case ParameterType::Text: return "";
    case ParameterType::Choice: {
      std::string out;
      for (std::size_t i = 0; i < parameter.choices.size(); ++i) {
        if (i > 0) out += i + 1 == parameter.choices.size() ? " or " : ", ";
        out += parameter.choices[i];
      }
      return out;
    }
    case ParameterType::Knots: return "s in [0, 1], d in " + parameter.range.text();
  }
  return "";
}

}  // namespace hf
