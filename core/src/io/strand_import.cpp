// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/io/strand_import.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include "hf/error_text.h"
#include "hf/file_extension.h"

namespace hf {

namespace {

// === Messages and numbers

Unexpected bad(const std::string& name, const std::string& what) {
  return makeError(ErrorCode::BadFormat, printable(name) + ": " + what);
}

Unexpected badLine(const std::string& name, std::size_t line, const std::string& what) {
  return makeError(ErrorCode::BadFormat,
                   printable(name) + ":" + std::to_string(line) + ": " + what);
}

std::string str(std::uint64_t value) { return std::to_string(value); }

/// A value from the file as a message shows it: printable, and cut after 40 bytes.
std::string shown(std::string_view text) {
  constexpr std::size_t kShown = 40;
  return printable(text.substr(0, kShown)) + (text.size() > kShown ? "..." : "");
}

bool parseDouble(std::string_view token, double& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  return !token.empty() && result.ec == std::errc() && result.ptr == end;
}

bool parseInteger(std::string_view token, long long& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  return !token.empty() && result.ec == std::errc() && result.ptr == end;
}

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

/// The next token of `rest` split at whitespace and at any of `separators`; empty at the end.
std::string_view nextToken(std::string_view& rest, std::string_view separators = {}) {
  auto separates = [&](char c) {
    return isSpace(c) || separators.find(c) != std::string_view::npos;
  };
  std::size_t i = 0;
  while (i < rest.size() && separates(rest[i])) ++i;
  std::size_t j = i;
  while (j < rest.size() && !separates(rest[j])) ++j;
  const std::string_view token = rest.substr(i, j - i);
  rest.remove_prefix(j);
  return token;
}

/// A little-endian value at `p`, whatever the host's byte order.
template <class T>
T loadLittleEndian(const char* p) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, p, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(bytes, bytes + sizeof(T));
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

bool finite(const Eigen::Vector3d& p) { return p.allFinite(); }

// === Collecting strands

/// The per-strand values a file may carry, with the defaults of files that carry none.
struct StrandTags {
  std::int32_t wisp = -1;
  std::uint8_t master = 0;
  StopReason stop = StopReason::WeakField;
};

/// Strands as they are read: points are appended, then the strand is ended; a strand of fewer
/// than 2 points is dropped and counted.
class Collector {
 public:
  void point(const Eigen::Vector3d& p) { result_.strands.points.push_back(p); }
  /// False when the points no longer fit StrandSet's 32-bit offsets.
  bool endStrand(const StrandTags& tags = {}) {
    StrandSet& s = result_.strands;
    if (s.points.size() - start_ < 2) {
      s.points.resize(start_);
      ++result_.skipped;
      return true;
    }
    if (s.points.size() > std::numeric_limits<std::uint32_t>::max()) return false;
    s.offsets.push_back(static_cast<std::uint32_t>(s.points.size()));
    s.wisp.push_back(tags.wisp);
    s.master.push_back(tags.master);
    s.stop.push_back(tags.stop);
    start_ = s.points.size();
    return true;
  }
  void reserve(std::size_t points) { result_.strands.points.reserve(points); }
  StrandImport take() { return std::move(result_); }

 private:
  StrandImport result_;
  std::size_t start_ = 0;
};

const char* const kTooManyPoints = "more than 4,294,967,295 points";

// === .hair (Cem Yuksel's format)

constexpr std::size_t kHairHeaderBytes = 128;
constexpr std::uint32_t kHairSegments = 1U << 0;
constexpr std::uint32_t kHairPoints = 1U << 1;
constexpr std::uint32_t kHairThickness = 1U << 2;
constexpr std::uint32_t kHairTransparency = 1U << 3;
constexpr std::uint32_t kHairColour = 1U << 4;

/// Checks every count of the header against the file size (before anything is allocated) and
/// that the hairs' segment counts add up to the point count.
std::optional<Unexpected> checkHairSizes(std::string_view bytes, const std::string& name) {
  const auto hairs = loadLittleEndian<std::uint32_t>(bytes.data() + 4);
  const auto points = loadLittleEndian<std::uint32_t>(bytes.data() + 8);
  const auto flags = loadLittleEndian<std::uint32_t>(bytes.data() + 12);
  const auto defaultSegments = loadLittleEndian<std::uint32_t>(bytes.data() + 16);
  if ((flags & kHairPoints) == 0) {
    return bad(name, "the header announces no points array (bit 1 of its flags is clear)");
  }
  const std::uint64_t body = bytes.size() - kHairHeaderBytes;
  const std::uint64_t segmentBytes = (flags & kHairSegments) != 0 ? 2ULL * hairs : 0;
  if (segmentBytes > body) {
    return bad(name, "header says " + str(hairs) + " hairs but the file holds " + str(body / 2) +
                         " segment counts");
  }
  const std::uint64_t perPoint = 12 + ((flags & kHairThickness) != 0 ? 4 : 0) +
                                 ((flags & kHairTransparency) != 0 ? 4 : 0) +
                                 ((flags & kHairColour) != 0 ? 12 : 0);
  const std::uint64_t held = (body - segmentBytes) / perPoint;
  if (points > held) {
    return bad(name, "header says " + str(points) + " points but the file holds " + str(held));
  }
  // With a segments array the hairs are backed by the file (2 bytes each); without one the
  // total is a product of two 32-bit numbers, which fits 64 bits.
  std::uint64_t total = std::uint64_t{hairs} * (std::uint64_t{defaultSegments} + 1);
  if ((flags & kHairSegments) != 0) {
    total = hairs;
    for (std::uint64_t h = 0; h < hairs; ++h) {
      total += loadLittleEndian<std::uint16_t>(bytes.data() + kHairHeaderBytes + 2 * h);
    }
  }
  if (total != points) {
    return bad(name, "the hairs' segment counts need " + str(total) +
                         " points but the header says " + str(points));
  }
  return std::nullopt;
}

Expected<StrandImport> parseHair(std::string_view bytes, const std::string& name) {
  if (bytes.size() < kHairHeaderBytes) {
    return bad(name, str(bytes.size()) + " bytes, shorter than the 128-byte .hair header");
  }
  if (bytes.substr(0, 4) != "HAIR")
    return bad(name, "not a .hair file (it does not start with HAIR)");
  if (auto problem = checkHairSizes(bytes, name)) return *problem;
  const auto hairs = loadLittleEndian<std::uint32_t>(bytes.data() + 4);
  const auto points = loadLittleEndian<std::uint32_t>(bytes.data() + 8);
  const auto flags = loadLittleEndian<std::uint32_t>(bytes.data() + 12);
  const auto defaultSegments = loadLittleEndian<std::uint32_t>(bytes.data() + 16);
  const bool hasSegments = (flags & kHairSegments) != 0;
  const char* segment = bytes.data() + kHairHeaderBytes;
  const char* p = segment + (hasSegments ? 2 * static_cast<std::size_t>(hairs) : 0);
  Collector collector;
  collector.reserve(points);
  std::uint64_t index = 0;
  for (std::uint32_t h = 0; h < hairs; ++h) {
    const std::uint64_t n =
        (hasSegments ? loadLittleEndian<std::uint16_t>(segment + 2 * std::size_t{h})
                     : defaultSegments) +
        std::uint64_t{1};
    for (std::uint64_t k = 0; k < n; ++k, ++index, p += 12) {
      const Eigen::Vector3d q(loadLittleEndian<float>(p), loadLittleEndian<float>(p + 4),
                              loadLittleEndian<float>(p + 8));
      if (!finite(q)) return bad(name, "point " + str(index) + " is not finite");
      collector.point(q);
    }
    collector.endStrand();
  }
  return collector.take();
}

// === .obj (`v` and `l` records)

/// One `l` record: its indices in the flat index array, 0-based, range-checked at the end (OBJ
/// allows an index to name a vertex defined later).
struct ObjLine {
  std::size_t line;
  std::size_t begin;
  std::size_t end;
};

struct ObjRecords {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<long long> indices;
  std::vector<ObjLine> lines;
  bool faces = false;
};

/// Reads one `l` record's indices (`i`, `i/t`, negative relative to the vertices so far).
std::optional<std::string> readObjLine(std::string_view rest, ObjRecords& records) {
  const std::size_t begin = records.indices.size();
  for (std::string_view token = nextToken(rest); !token.empty(); token = nextToken(rest)) {
    const std::string_view vertex = token.substr(0, token.find('/'));
    long long index = 0;
    if (!parseInteger(vertex, index)) return "bad vertex index '" + shown(token) + "'";
    const auto count = static_cast<long long>(records.vertices.size());
    if (index == 0) return std::string("vertex index 0 (OBJ indices count from 1)");
    if (index < 0 && index < -count) {
      return "vertex index " + std::to_string(index) + " reaches before the first vertex";
    }
    records.indices.push_back(index < 0 ? count + index : index - 1);
  }
  if (records.indices.size() == begin) return std::string("l record without vertex indices");
  return std::nullopt;
}

Expected<ObjRecords> readObjRecords(std::string_view text, const std::string& name) {
  ObjRecords records;
  std::size_t lineNumber = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    std::string_view rest = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++lineNumber;
    rest = rest.substr(0, rest.find('#'));
    const std::string_view keyword = nextToken(rest);
    if (keyword == "v") {
      Eigen::Vector3d p;
      for (int a = 0; a < 3; ++a) {
        const std::string_view token = nextToken(rest);
        if (token.empty()) return badLine(name, lineNumber, "vertex needs 3 coordinates");
        if (!parseDouble(token, p[a])) {
          return badLine(name, lineNumber, "bad vertex coordinate '" + shown(token) + "'");
        }
      }
      if (!finite(p)) return badLine(name, lineNumber, "vertex coordinate is not finite");
      records.vertices.push_back(p);
    } else if (keyword == "l") {
      const std::size_t begin = records.indices.size();
      if (auto problem = readObjLine(rest, records)) return badLine(name, lineNumber, *problem);
      records.lines.push_back({lineNumber, begin, records.indices.size()});
    } else if (keyword == "f") {
      records.faces = true;
    }
  }
  return records;
}

Expected<StrandImport> parseObj(std::string_view text, const std::string& name) {
  auto read = readObjRecords(text, name);
  if (!read) return Unexpected{read.error()};
  const ObjRecords& records = *read;
  if (records.lines.empty() && !records.vertices.empty()) {
    return bad(name, str(records.vertices.size()) + " vertices but no line (l) records" +
                         (records.faces ? ": a mesh, not strands" : ""));
  }
  for (const ObjLine& line : records.lines) {
    for (std::size_t k = line.begin; k < line.end; ++k) {
      const long long index = records.indices[k];
      if (index >= static_cast<long long>(records.vertices.size())) {
        return badLine(name, line.line,
                       "vertex index " + std::to_string(index + 1) + " is past the last vertex (" +
                           str(records.vertices.size()) + ")");
      }
    }
  }
  // `--obj-segments` form: consecutive 2-index records that continue the previous one (its end
  // is their start) are one strand.
  Collector collector;
  bool started = false;
  bool previousSegment = false;
  long long previousEnd = -1;
  for (const ObjLine& line : records.lines) {
    const bool segment = line.end - line.begin == 2;
    std::size_t k = line.begin;
    if (segment && previousSegment && records.indices[k] == previousEnd) {
      ++k;
    } else if (started && !collector.endStrand()) {
      return bad(name, kTooManyPoints);
    }
    started = true;
    for (; k < line.end; ++k) {
      collector.point(records.vertices[static_cast<std::size_t>(records.indices[k])]);
    }
    previousSegment = segment;
    previousEnd = records.indices[line.end - 1];
  }
  if (started && !collector.endStrand()) return bad(name, kTooManyPoints);
  return collector.take();
}

// === A tolerant scan of XML, enough for VTK's PolyData files

/// An element found in the text: its start tag (between `<` and `>`) and its content.
struct XmlElement {
  std::string_view tag;
  std::string_view content;
  std::size_t end = 0;  ///< just past the element in the searched text
  bool closed = true;   ///< false when the end tag is missing
};

/// The position of the start tag `<tagName` (followed by whitespace, `>` or `/`) from `from`.
std::size_t findTag(std::string_view text, std::string_view tagName, std::size_t from) {
  for (std::size_t at = text.find('<', from); at != std::string_view::npos;
       at = text.find('<', at + 1)) {
    if (text.substr(at + 1, tagName.size()) != tagName) continue;
    const std::size_t after = at + 1 + tagName.size();
    if (after < text.size() && (isSpace(text[after]) || text[after] == '>' || text[after] == '/')) {
      return at;
    }
  }
  return std::string_view::npos;
}

std::optional<XmlElement> findElement(std::string_view text, std::string_view tagName,
                                      std::size_t from = 0) {
  const std::size_t at = findTag(text, tagName, from);
  if (at == std::string_view::npos) return std::nullopt;
  XmlElement element;
  const std::size_t close = text.find('>', at);
  if (close == std::string_view::npos) {
    element.tag = text.substr(at + 1);
    element.end = text.size();
    element.closed = false;
    return element;
  }
  element.tag = text.substr(at + 1, close - at - 1);
  if (!element.tag.empty() && element.tag.back() == '/') {
    element.end = close + 1;
    return element;
  }
  const std::string endTag = "</" + std::string(tagName);
  const std::size_t finish = text.find(endTag, close + 1);
  if (finish == std::string_view::npos) {
    element.content = text.substr(close + 1);
    element.end = text.size();
    element.closed = false;
    return element;
  }
  element.content = text.substr(close + 1, finish - close - 1);
  const std::size_t endClose = text.find('>', finish);
  element.end = endClose == std::string_view::npos ? text.size() : endClose + 1;
  return element;
}

/// The value of attribute `key` in a start tag, if present.
std::optional<std::string_view> attribute(std::string_view tag, std::string_view key) {
  for (std::size_t at = tag.find(key); at != std::string_view::npos; at = tag.find(key, at + 1)) {
    if (at == 0 || !isSpace(tag[at - 1])) continue;
    std::size_t i = at + key.size();
    while (i < tag.size() && isSpace(tag[i])) ++i;
    if (i >= tag.size() || tag[i] != '=') continue;
    ++i;
    while (i < tag.size() && isSpace(tag[i])) ++i;
    if (i >= tag.size() || (tag[i] != '"' && tag[i] != '\'')) continue;
    const std::size_t finish = tag.find(tag[i], i + 1);
    if (finish == std::string_view::npos) return std::nullopt;
    return tag.substr(i + 1, finish - i - 1);
  }
  return std::nullopt;
}

// === VTK DataArrays

/// Base64 text to bytes, skipping whitespace; padding may end a block mid-stream (a header
/// encoded apart from its data) and decoding goes on after it.
std::optional<std::string> decodeBase64(std::string_view text) {
  std::string out;
  out.reserve(text.size() / 4 * 3 + 3);
  std::uint32_t quantum = 0;
  int have = 0;
  int padding = 0;
  for (const char c : text) {
    if (isSpace(c)) continue;
    int value = -1;
    if (c >= 'A' && c <= 'Z')
      value = c - 'A';
    else if (c >= 'a' && c <= 'z')
      value = c - 'a' + 26;
    else if (c >= '0' && c <= '9')
      value = c - '0' + 52;
    else if (c == '+')
      value = 62;
    else if (c == '/')
      value = 63;
    else if (c == '=')
      value = 0;
    if (value < 0) return std::nullopt;
    if (c == '=')
      ++padding;
    else if (padding > 0)
      return std::nullopt;  // data after padding inside one quantum
    quantum = quantum << 6 | static_cast<std::uint32_t>(value);
    if (++have == 4) {
      if (padding > 2) return std::nullopt;
      out += static_cast<char>((quantum >> 16) & 0xFF);
      if (padding < 2) out += static_cast<char>((quantum >> 8) & 0xFF);
      if (padding < 1) out += static_cast<char>(quantum & 0xFF);
      quantum = 0;
      have = 0;
      padding = 0;
    }
  }
  if (have != 0) return std::nullopt;
  return out;
}

/// VTK's scalar types: byte size, whether floating point and whether signed.
struct ScalarType {
  std::size_t size;
  bool floating;
  bool isSigned;
};

std::optional<ScalarType> scalarType(std::string_view type) {
  if (type == "Float32") return ScalarType{4, true, true};
  if (type == "Float64") return ScalarType{8, true, true};
  if (type == "Int8") return ScalarType{1, false, true};
  if (type == "UInt8") return ScalarType{1, false, false};
  if (type == "Int16") return ScalarType{2, false, true};
  if (type == "UInt16") return ScalarType{2, false, false};
  if (type == "Int32") return ScalarType{4, false, true};
  if (type == "UInt32") return ScalarType{4, false, false};
  if (type == "Int64") return ScalarType{8, false, true};
  if (type == "UInt64") return ScalarType{8, false, false};
  return std::nullopt;
}

/// One binary value as T (double or long long); false when it does not fit T.
template <class T>
bool binaryValue(const char* p, const ScalarType& type, T& value) {
  if (type.floating) {
    value =
        static_cast<T>(type.size == 4 ? loadLittleEndian<float>(p) : loadLittleEndian<double>(p));
    return true;
  }
  if (!type.isSigned && type.size == 8) {
    const auto v = loadLittleEndian<std::uint64_t>(p);
    if (v > static_cast<std::uint64_t>(std::numeric_limits<long long>::max())) return false;
    value = static_cast<T>(v);
    return true;
  }
  long long v = 0;
  switch (type.size) {
    case 1:
      v = type.isSigned ? static_cast<long long>(loadLittleEndian<std::int8_t>(p))
                        : static_cast<long long>(loadLittleEndian<std::uint8_t>(p));
      break;
    case 2:
      v = type.isSigned ? static_cast<long long>(loadLittleEndian<std::int16_t>(p))
                        : static_cast<long long>(loadLittleEndian<std::uint16_t>(p));
      break;
    case 4:
      v = type.isSigned ? static_cast<long long>(loadLittleEndian<std::int32_t>(p))
                        : static_cast<long long>(loadLittleEndian<std::uint32_t>(p));
      break;
    default:
      v = loadLittleEndian<std::int64_t>(p);
      break;
  }
  value = static_cast<T>(v);
  return true;
}

/// The values of an inline DataArray (ascii or uncompressed base64 binary) as T: double for
/// coordinates, long long for integer arrays (which must then have an integer type).
template <class T>
Expected<std::vector<T>> decodeArray(const XmlElement& array, std::size_t headerBytes,
                                     const std::string& name) {
  const std::string label =
      "DataArray \"" + shown(attribute(array.tag, "Name").value_or("")) + "\"";
  if (!array.closed) return bad(name, label + " is not closed");
  const std::string_view typeName = attribute(array.tag, "type").value_or("");
  const auto type = scalarType(typeName);
  if (!type) return bad(name, label + ": type '" + shown(typeName) + "' is not read");
  if (std::is_integral_v<T> && type->floating) {
    return bad(name, label + ": expected an integer type, not " + std::string(typeName));
  }
  const std::string_view format = attribute(array.tag, "format").value_or("ascii");
  // The values end where a nested element begins (VTK writes an <InformationKey> after them).
  const std::string_view data = array.content.substr(0, array.content.find('<'));
  std::vector<T> values;
  if (format == "ascii") {
    std::string_view rest = data;
    for (std::string_view token = nextToken(rest); !token.empty(); token = nextToken(rest)) {
      T value{};
      bool ok = false;
      if constexpr (std::is_integral_v<T>) {
        ok = parseInteger(token, value);
      } else {
        ok = parseDouble(token, value);
      }
      if (!ok) return bad(name, label + ": bad value '" + shown(token) + "'");
      values.push_back(value);
    }
    return values;
  }
  if (format == "appended")
    return bad(name, label + ": appended data is not read (write inline data)");
  if (format != "binary") return bad(name, label + ": unknown format '" + shown(format) + "'");
  const auto bytes = decodeBase64(data);
  if (!bytes) return bad(name, label + ": bad base64 data");
  if (bytes->size() < headerBytes)
    return bad(name, label + ": binary data shorter than its header");
  const std::uint64_t declared = headerBytes == 8 ? loadLittleEndian<std::uint64_t>(bytes->data())
                                                  : loadLittleEndian<std::uint32_t>(bytes->data());
  const std::uint64_t held = bytes->size() - headerBytes;
  if (declared > held) {
    return bad(
        name, label + ": header says " + str(declared) + " bytes but the array holds " + str(held));
  }
  if (declared % type->size != 0) {
    return bad(name, label + ": " + str(declared) + " bytes is not a whole number of " +
                         std::string(typeName) + " values");
  }
  values.resize(static_cast<std::size_t>(declared / type->size));
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!binaryValue(bytes->data() + headerBytes + i * type->size, *type, values[i])) {
      return bad(name, label + ": value " + str(i) + " is out of range");
    }
  }
  return values;
}

/// The DataArray named `arrayName` in `section`, or the first one when `arrayName` is empty.
std::optional<XmlElement> findArray(std::string_view section, std::string_view arrayName) {
  for (auto array = findElement(section, "DataArray"); array;
       array = findElement(section, "DataArray", array->end)) {
    if (arrayName.empty() || attribute(array->tag, "Name") == arrayName) return array;
    if (!array->closed) break;
  }
  return std::nullopt;
}

// === .vtp

/// The optional per-line CellData arrays wisp, master and stop, range-checked.
Expected<std::vector<StrandTags>> readCellTags(const std::optional<XmlElement>& cellData,
                                               std::size_t lines, std::size_t headerBytes,
                                               const std::string& name) {
  std::vector<StrandTags> tags(lines);
  if (!cellData) return tags;
  for (const char* key : {"wisp", "master", "stop"}) {
    const auto array = findArray(cellData->content, key);
    if (!array) continue;
    auto values = decodeArray<long long>(*array, headerBytes, name);
    if (!values) return Unexpected{values.error()};
    const std::string label = std::string("cell array \"") + key + "\"";
    if (values->size() != lines) {
      return bad(name,
                 label + " has " + str(values->size()) + " values for " + str(lines) + " lines");
    }
    for (std::size_t i = 0; i < lines; ++i) {
      const long long v = (*values)[i];
      const std::string key1 = key;
      if (key1 == "wisp" && (v < std::numeric_limits<std::int32_t>::min() ||
                             v > std::numeric_limits<std::int32_t>::max())) {
        return bad(name, label + ": value " + std::to_string(v) + " is out of the Int32 range");
      }
      if (key1 == "master" && v != 0 && v != 1) {
        return bad(name, label + ": value " + std::to_string(v) + " is not 0 or 1");
      }
      if (key1 == "stop" && (v < 0 || v >= kStopReasonCount)) {
        return bad(name, label + ": value " + std::to_string(v) + " is not a stop reason (0 to " +
                             std::to_string(kStopReasonCount - 1) + ")");
      }
      if (key1 == "wisp") tags[i].wisp = static_cast<std::int32_t>(v);
      if (key1 == "master") tags[i].master = static_cast<std::uint8_t>(v);
      if (key1 == "stop") tags[i].stop = static_cast<StopReason>(v);
    }
  }
  return tags;
}

/// A count attribute of a Piece (absent means 0).
std::optional<std::size_t> countAttribute(std::string_view tag, std::string_view key) {
  const auto text = attribute(tag, key);
  if (!text) return 0;
  long long value = 0;
  if (!parseInteger(*text, value) || value < 0) return std::nullopt;
  return static_cast<std::size_t>(value);
}

/// The points of a Piece, checked against NumberOfPoints.
Expected<std::vector<double>> readVtpPoints(const XmlElement& piece, std::size_t count,
                                            std::size_t headerBytes, const std::string& name) {
  const auto points = findElement(piece.content, "Points");
  if (!points) {
    if (count == 0) return std::vector<double>{};
    return bad(name, "a Piece of " + str(count) + " points has no <Points> element");
  }
  const auto array = findArray(points->content, "");
  if (!array) return bad(name, "<Points> holds no DataArray");
  if (attribute(array->tag, "NumberOfComponents").value_or("1") != "3") {
    return bad(name, "the Points DataArray does not have 3 components");
  }
  auto values = decodeArray<double>(*array, headerBytes, name);
  if (!values) return values;
  if (values->size() % 3 != 0 || values->size() / 3 != count) {
    return bad(name, "Points holds " + str(values->size()) + " values but NumberOfPoints=\"" +
                         str(count) + "\" needs 3 per point");
  }
  for (std::size_t i = 0; i < values->size(); ++i) {
    if (!std::isfinite((*values)[i])) return bad(name, "point " + str(i / 3) + " is not finite");
  }
  return values;
}

/// The Lines of a Piece: connectivity and offsets (cell ends), checked against the counts.
Expected<std::pair<std::vector<long long>, std::vector<long long>>> readVtpLines(
    const XmlElement& piece, std::size_t lines, std::size_t points, std::size_t headerBytes,
    const std::string& name) {
  std::vector<long long> connectivity;
  std::vector<long long> offsets;
  const auto section = findElement(piece.content, "Lines");
  if (!section) {
    if (lines == 0) return std::pair{connectivity, offsets};
    return bad(name, "a Piece of " + str(lines) + " lines has no <Lines> element");
  }
  for (auto* target : {&connectivity, &offsets}) {
    const char* key = target == &connectivity ? "connectivity" : "offsets";
    const auto array = findArray(section->content, key);
    if (!array && lines == 0) return std::pair{connectivity, offsets};
    if (!array) return bad(name, std::string("<Lines> has no \"") + key + "\" DataArray");
    auto values = decodeArray<long long>(*array, headerBytes, name);
    if (!values) return Unexpected{values.error()};
    *target = std::move(*values);
  }
  if (offsets.size() != lines) {
    return bad(name, "Lines offsets hold " + str(offsets.size()) + " values but NumberOfLines=\"" +
                         str(lines) + "\"");
  }
  long long previous = 0;
  for (const long long end : offsets) {
    if (end < previous) return bad(name, "Lines offsets decrease (" + std::to_string(end) + ")");
    previous = end;
  }
  if (static_cast<std::uint64_t>(previous) != connectivity.size()) {
    return bad(name, "Lines offsets end at " + std::to_string(previous) +
                         " but connectivity holds " + str(connectivity.size()) + " indices");
  }
  for (const long long index : connectivity) {
    if (index < 0 || static_cast<std::uint64_t>(index) >= points) {
      return bad(name, "Lines connectivity index " + std::to_string(index) +
                           " is not a point (0 to " +
                           std::to_string(static_cast<long long>(points) - 1) + ")");
    }
  }
  return std::pair{std::move(connectivity), std::move(offsets)};
}

std::optional<Unexpected> readVtpPiece(const XmlElement& piece, std::size_t headerBytes,
                                       const std::string& name, Collector& collector) {
  if (!piece.closed) return bad(name, "<Piece> is not closed");
  const auto points = countAttribute(piece.tag, "NumberOfPoints");
  const auto lines = countAttribute(piece.tag, "NumberOfLines");
  if (!points || !lines) return bad(name, "bad NumberOfPoints or NumberOfLines in <Piece>");
  if (*lines == 0 && *points > 0) {
    // A mesh or a point cloud: refused rather than read as no strands.
    return bad(name, "a Piece of " + str(*points) + " points but no lines: not strands");
  }
  const auto coordinates = readVtpPoints(piece, *points, headerBytes, name);
  if (!coordinates) return Unexpected{coordinates.error()};
  const auto cells = readVtpLines(piece, *lines, *points, headerBytes, name);
  if (!cells) return Unexpected{cells.error()};
  const auto tags = readCellTags(findElement(piece.content, "CellData"), *lines, headerBytes, name);
  if (!tags) return Unexpected{tags.error()};
  const auto& [connectivity, offsets] = *cells;
  std::size_t k = 0;
  for (std::size_t line = 0; line < *lines; ++line) {
    for (; k < static_cast<std::size_t>(offsets[line]); ++k) {
      const std::size_t i = 3 * static_cast<std::size_t>(connectivity[k]);
      collector.point({(*coordinates)[i], (*coordinates)[i + 1], (*coordinates)[i + 2]});
    }
    if (!collector.endStrand((*tags)[line])) return bad(name, kTooManyPoints);
  }
  return std::nullopt;
}

Expected<StrandImport> parseVtp(std::string_view text, const std::string& name) {
  const auto file = findElement(text, "VTKFile");
  if (!file) return bad(name, "not a VTK XML file (no <VTKFile> element)");
  if (!file->closed) return bad(name, "<VTKFile> is not closed (the file is cut short?)");
  const std::string_view type = attribute(file->tag, "type").value_or("");
  if (type != "PolyData") {
    return bad(name, "a VTK XML " + shown(type) + " file, not PolyData");
  }
  if (const auto compressor = attribute(file->tag, "compressor");
      compressor && !compressor->empty()) {
    return bad(name, "compressed data (" + shown(*compressor) +
                         ") is not read: save the .vtp uncompressed");
  }
  if (attribute(file->tag, "byte_order").value_or("LittleEndian") != "LittleEndian") {
    return bad(name, "big-endian data is not read: save the .vtp little-endian");
  }
  const std::string_view header = attribute(file->tag, "header_type").value_or("UInt32");
  if (header != "UInt32" && header != "UInt64") {
    return bad(name, "header_type '" + shown(header) + "' is not read (UInt32 or UInt64)");
  }
  if (findTag(file->content, "AppendedData", 0) != std::string_view::npos) {
    return bad(name, "appended data is not read: save the .vtp with inline data (ascii or binary)");
  }
  const auto polyData = findElement(file->content, "PolyData");
  if (!polyData) return bad(name, "no <PolyData> element");
  const std::size_t headerBytes = header == "UInt64" ? 8 : 4;
  Collector collector;
  bool any = false;
  for (auto piece = findElement(polyData->content, "Piece"); piece;
       piece = findElement(polyData->content, "Piece", piece->end)) {
    if (auto problem = readVtpPiece(*piece, headerBytes, name, collector)) return *problem;
    any = true;
  }
  if (!any) return bad(name, "no <Piece> element");
  return collector.take();
}

// === .usda (linear BasisCurves)

/// When a comment or string starts at `i`, the position of its last character (npos when it is
/// not closed); otherwise `i`.
std::size_t skipCommentOrString(std::string_view text, std::size_t i) {
  const char c = text[i];
  if (c == '#') return text.find('\n', i);
  if (c != '"' && c != '\'') return i;
  const bool triple = text.substr(i, 3) == std::string(3, c);
  const std::size_t close = triple ? text.find(std::string(3, c), i + 3) : text.find(c, i + 1);
  if (close == std::string_view::npos) return close;
  return close + (triple ? 2 : 0);
}

/// The position just past the `}` that closes the `{` at `open`, skipping strings and
/// comments; npos when it is not closed.
std::size_t matchingBrace(std::string_view text, std::size_t open) {
  int depth = 0;
  for (std::size_t i = open; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '#' || c == '"' || c == '\'') {
      i = skipCommentOrString(text, i);
      if (i == std::string_view::npos) return i;
    } else if (c == '{') {
      ++depth;
    } else if (c == '}' && --depth == 0) {
      return i + 1;
    }
  }
  return std::string_view::npos;
}

/// The text after `key =` in `body` (key preceded by whitespace), or npos.
std::size_t valueAfter(std::string_view body, std::string_view key) {
  for (std::size_t at = body.find(key); at != std::string_view::npos; at = body.find(key, at + 1)) {
    if (at == 0 || !isSpace(body[at - 1])) continue;
    std::size_t i = at + key.size();
    while (i < body.size() && isSpace(body[i])) ++i;
    if (i < body.size() && body[i] == '=') return i + 1;
  }
  return std::string_view::npos;
}

/// The inside of the `[...]` array value of `key`, nullopt when the key is absent; an error
/// when it is not an array.
Expected<std::optional<std::string_view>> arrayValue(std::string_view body, std::string_view key,
                                                     const std::string& context) {
  std::size_t i = valueAfter(body, key);
  if (i == std::string_view::npos) return std::optional<std::string_view>{};
  while (i < body.size() && isSpace(body[i])) ++i;
  if (i >= body.size() || body[i] != '[')
    return bad(context, std::string(key) + " is not an array");
  const std::size_t close = body.find(']', i);
  if (close == std::string_view::npos) return bad(context, std::string(key) + " has no closing ]");
  return std::optional<std::string_view>{body.substr(i + 1, close - i - 1)};
}

Expected<std::vector<long long>> intArray(std::string_view text, std::string_view key,
                                          const std::string& context) {
  std::vector<long long> values;
  for (std::string_view token = nextToken(text, ","); !token.empty();
       token = nextToken(text, ",")) {
    long long value = 0;
    if (!parseInteger(token, value)) {
      return bad(context, std::string(key) + ": bad integer '" + shown(token) + "'");
    }
    values.push_back(value);
  }
  return values;
}

Expected<std::vector<Eigen::Vector3d>> pointArray(std::string_view text, double scale,
                                                  const std::string& context) {
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0;;) {
    while (i < text.size() && (isSpace(text[i]) || text[i] == ',')) ++i;
    if (i >= text.size()) break;
    const std::size_t close = text.find(')', i);
    if (text[i] != '(' || close == std::string_view::npos) {
      return bad(context, "points[" + str(points.size()) + "] is not an (x, y, z) tuple");
    }
    std::string_view inside = text.substr(i + 1, close - i - 1);
    Eigen::Vector3d p;
    for (int a = 0; a < 3; ++a) {
      if (!parseDouble(nextToken(inside, ","), p[a])) {
        return bad(context, "points[" + str(points.size()) + "] is not an (x, y, z) tuple");
      }
    }
    if (!nextToken(inside, ",").empty()) {
      return bad(context, "points[" + str(points.size()) + "] has more than 3 coordinates");
    }
    if (!finite(p)) return bad(context, "points[" + str(points.size()) + "] is not finite");
    points.push_back(p * scale);
    i = close + 1;
  }
  return points;
}

/// The uniform primvars wisp, master and stop of a prim of `curves` curves, where present.
Expected<std::vector<StrandTags>> readUsdTags(std::string_view body, std::size_t curves,
                                              const std::string& context) {
  std::vector<StrandTags> tags(curves);
  for (const char* key : {"primvars:wisp", "primvars:master", "primvars:stop"}) {
    const auto text = arrayValue(body, key, context);
    if (!text) return Unexpected{text.error()};
    if (!*text) continue;
    const auto values = intArray(**text, key, context);
    if (!values) return Unexpected{values.error()};
    if (values->size() != curves) {
      return bad(context, std::string(key) + " has " + str(values->size()) + " values for " +
                              str(curves) + " curves");
    }
    const std::string which = key;
    for (std::size_t i = 0; i < curves; ++i) {
      const long long v = (*values)[i];
      const bool ok = which == "primvars:wisp" ? v >= std::numeric_limits<std::int32_t>::min() &&
                                                     v <= std::numeric_limits<std::int32_t>::max()
                      : which == "primvars:master" ? v == 0 || v == 1
                                                   : v >= 0 && v < kStopReasonCount;
      if (!ok) return bad(context, which + ": value " + std::to_string(v) + " is out of range");
      if (which == "primvars:wisp") tags[i].wisp = static_cast<std::int32_t>(v);
      if (which == "primvars:master") tags[i].master = static_cast<std::uint8_t>(v);
      if (which == "primvars:stop") tags[i].stop = static_cast<StopReason>(v);
    }
  }
  return tags;
}

/// The quoted value of `uniform token key = "..."`, if present.
std::optional<std::string_view> tokenValue(std::string_view body, std::string_view key) {
  std::size_t i = valueAfter(body, key);
  if (i == std::string_view::npos) return std::nullopt;
  while (i < body.size() && isSpace(body[i])) ++i;
  if (i >= body.size() || body[i] != '"') return std::nullopt;
  const std::size_t close = body.find('"', i + 1);
  if (close == std::string_view::npos) return std::nullopt;
  return body.substr(i + 1, close - i - 1);
}

std::optional<Unexpected> readCurves(std::string_view body, double scale,
                                     const std::string& context, Collector& collector) {
  const std::string_view type = tokenValue(body, "type").value_or("cubic");
  if (type != "linear") {
    return bad(context, "curve type \"" + shown(type) +
                            "\" is not read (linear BasisCurves only; cubic is USD's default)");
  }
  const auto countsText = arrayValue(body, "curveVertexCounts", context);
  if (!countsText) return Unexpected{countsText.error()};
  const auto pointsText = arrayValue(body, "points", context);
  if (!pointsText) return Unexpected{pointsText.error()};
  if (!*countsText || !*pointsText) return bad(context, "no curveVertexCounts or no points array");
  const auto counts = intArray(**countsText, "curveVertexCounts", context);
  if (!counts) return Unexpected{counts.error()};
  const auto points = pointArray(**pointsText, scale, context);
  if (!points) return Unexpected{points.error()};
  std::uint64_t total = 0;
  for (const long long n : *counts) {
    if (n < 0 || static_cast<std::uint64_t>(n) > points->size()) {
      return bad(context, "curveVertexCounts value " + std::to_string(n) + " is out of range");
    }
    total += static_cast<std::uint64_t>(n);
  }
  if (total != points->size()) {
    return bad(context, "curveVertexCounts add up to " + str(total) + " points but points holds " +
                            str(points->size()));
  }
  const auto tags = readUsdTags(body, counts->size(), context);
  if (!tags) return Unexpected{tags.error()};
  std::size_t k = 0;
  for (std::size_t c = 0; c < counts->size(); ++c) {
    for (long long j = 0; j < (*counts)[c]; ++j) collector.point((*points)[k++]);
    if (!collector.endStrand((*tags)[c])) return bad(context, kTooManyPoints);
  }
  return std::nullopt;
}

/// The position of the next `def BasisCurves` from `from`, outside comments and strings.
std::size_t nextBasisCurves(std::string_view text, std::size_t from) {
  constexpr std::string_view kType = "BasisCurves";
  for (std::size_t i = from; i < text.size(); ++i) {
    i = skipCommentOrString(text, i);
    if (i == std::string_view::npos) return i;
    if (text.substr(i, 3) != "def" || (i > 0 && !isSpace(text[i - 1]))) continue;
    std::size_t j = i + 3;
    while (j < text.size() && isSpace(text[j])) ++j;
    if (j > i + 3 && text.substr(j, kType.size()) == kType) return j + kType.size();
  }
  return std::string_view::npos;
}

/// The layer's metersPerUnit (1 when unset), read from its metadata before the first prim.
Expected<double> metersPerUnit(std::string_view text, const std::string& name) {
  const std::size_t firstPrim =
      std::min({text.find("\ndef "), text.find("\nover "), text.find("\nclass ")});
  const std::string_view metadata = text.substr(0, firstPrim);
  std::size_t i = valueAfter(metadata, "metersPerUnit");
  if (i == std::string_view::npos) return 1.0;
  std::string_view rest = metadata.substr(i);
  double value = 0.0;
  if (!parseDouble(nextToken(rest, ")"), value) || !std::isfinite(value) || value <= 0.0) {
    return bad(name, "metersPerUnit is not a positive number");
  }
  return value;
}

Expected<StrandImport> parseUsda(std::string_view text, const std::string& name) {
  if (text.substr(0, 8) == "PXR-USDC") {
    return bad(name,
               "binary USD (usdc) is not read: convert it to text with usdcat FILE -o FILE.usda");
  }
  if (text.substr(0, 5) != "#usda")
    return bad(name, "not a USD text file (it does not start with #usda)");
  const auto scale = metersPerUnit(text, name);
  if (!scale) return Unexpected{scale.error()};
  Collector collector;
  bool any = false;
  for (std::size_t at = nextBasisCurves(text, 0); at != std::string_view::npos;
       at = nextBasisCurves(text, at)) {
    const std::size_t quote = text.find('"', at);
    const std::size_t quoteEnd =
        quote == std::string_view::npos ? quote : text.find('"', quote + 1);
    const std::size_t open =
        quoteEnd == std::string_view::npos ? quoteEnd : text.find('{', quoteEnd);
    if (open == std::string_view::npos)
      return bad(name, "a BasisCurves prim without a name or body");
    const std::string context =
        name + ": prim \"" + shown(text.substr(quote + 1, quoteEnd - quote - 1)) + "\"";
    const std::size_t close = matchingBrace(text, open);
    if (close == std::string_view::npos)
      return makeError(ErrorCode::BadFormat, printable(context) + " is not closed");
    if (auto problem = readCurves(text.substr(open, close - open), *scale, context, collector)) {
      return *problem;
    }
    any = true;
    at = close;
  }
  if (!any) return bad(name, "no BasisCurves prim");
  return collector.take();
}

}  // namespace

Expected<ExportFormat> importFormatFor(const std::filesystem::path& path) {
  const std::string extension = lowerExtension(path);
  if (extension == ".vtp") return ExportFormat::Vtp;
  if (extension == ".obj") return ExportFormat::Obj;
  if (extension == ".hair") return ExportFormat::Hair;
  if (extension == ".usda" || extension == ".usd") return ExportFormat::Usda;
  const std::string file = printable(path);
  if (extension == ".usdc") {
    return makeError(ErrorCode::BadFormat,
                     file +
                         ": binary USD (usdc) is not read: convert it to text with usdcat FILE "
                         "-o FILE.usda");
  }
  if (extension == ".vti") {
    return makeError(ErrorCode::BadFormat,
                     file +
                         ": .vti holds a vector field, not strands (expected .hair, .obj, .vtp "
                         "or .usda)");
  }
  if (extension.empty()) {
    return makeError(ErrorCode::BadFormat,
                     file +
                         ": no extension to tell the strand format (expected .hair, .obj, .vtp "
                         "or .usda)");
  }
  return makeError(ErrorCode::BadFormat, file + ": unknown strand format '" + printable(extension) +
                                             "' (expected .hair, .obj, .vtp or .usda)");
}

Expected<StrandImport> parseStrandImport(std::string_view bytes, ExportFormat format,
                                         const std::string& name) {
  switch (format) {
    case ExportFormat::Hair:
      return parseHair(bytes, name);
    case ExportFormat::Obj:
      return parseObj(bytes, name);
    case ExportFormat::Vtp:
      return parseVtp(bytes, name);
    case ExportFormat::Usda:
      return parseUsda(bytes, name);
    case ExportFormat::Vti:
      break;
  }
  return bad(name, ".vti holds a vector field, not strands (expected .hair, .obj, .vtp or .usda)");
}

Expected<StrandImport> importStrands(const std::filesystem::path& path) {
  const auto format = importFormatFor(path);
  if (!format) return Unexpected{format.error()};
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    return makeError(ErrorCode::FileNotFound, printable(path) + ": cannot open (is a directory)");
  }
  std::ifstream stream(path, std::ios::binary);
  if (!stream) {
    const std::string reason =
        std::filesystem::exists(path, ec) ? "permission denied or unreadable" : "no such file";
    return makeError(ErrorCode::FileNotFound, printable(path) + ": cannot open (" + reason + ")");
  }
  std::ostringstream bytes;
  bytes << stream.rdbuf();
  if (stream.bad()) return makeError(ErrorCode::FileNotFound, printable(path) + ": read error");
  return parseStrandImport(bytes.view(), *format, path.string());
}

Expected<StrandSet> readStrands(const std::filesystem::path& path) {
  auto read = importStrands(path);
  if (!read) return Unexpected{read.error()};
  return std::move(read->strands);
}

Expected<StrandSet> parseStrands(std::string_view bytes, ExportFormat format,
                                 const std::string& name) {
  auto read = parseStrandImport(bytes, format, name);
  if (!read) return Unexpected{read.error()};
  return std::move(read->strands);
}

}  // namespace hf
