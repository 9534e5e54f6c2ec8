// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

namespace hf {

// === Names inside one-line messages

/// \brief `text` made safe to embed in a one-line message: every control character (line
/// breaks, tabs, escape sequences, DEL) becomes a C-style escape (`\n`, `\r`, `\t`, `\x1b`),
/// and so do Unicode's own line breaks (U+0085, U+2028, U+2029 become `\u2028`...); every
/// other byte, UTF-8 included, is kept. Core applies it to every name it did not write itself
/// (document keys and values, file names) so that no message ever spans two lines.
inline std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const auto byte = static_cast<unsigned char>(c);
    const std::string_view rest = text.substr(i);
    if (rest.substr(0, 2) == "\xc2\x85") {
      out += "\\u0085";
      ++i;
    } else if (rest.substr(0, 3) == "\xe2\x80\xa8" || rest.substr(0, 3) == "\xe2\x80\xa9") {
      out += rest[2] == '\xa8' ? "\\u2028" : "\\u2029";
      i += 2;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (byte < 0x20 || byte == 0x7f) {
      char escaped[5];
      std::snprintf(escaped, sizeof(escaped), "\\x%02x", static_cast<unsigned>(byte));
      out += escaped;
    } else {
      out += c;
    }
  }
  return out;
}

inline std::string printable(const std::string& text) { return printable(std::string_view(text)); }
inline std::string printable(const char* text) { return printable(std::string_view(text)); }

/// \brief A file name as a one-line message shows it (`printable` of its text).
inline std::string printable(const std::filesystem::path& path) { return printable(path.string()); }

}  // namespace hf
