// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cctype>
#include <filesystem>
#include <string>

namespace hf {

// === File names

/// \brief The extension of `path` with its dot, in lower case (ASCII only): ".obj" for
/// "Head.OBJ", empty when the name has none. Readers and writers pick formats by it.
inline std::string lowerExtension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

}  // namespace hf
