// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <string>

#include "hf/document/hairstyle_document.h"
#include "hf/expected.h"
#include "hf/io/atomic_file.h"  // writeFileAtomically, for callers that found it here

namespace hf {

/// \brief Parses a hairstyle document from JSON text. Missing keys take their documented
/// defaults; unknown keys are errors. Every error names the key path ("curves[1].points[3]")
/// and what is wrong; nothing is half-loaded.
Expected<HairstyleDocument> parseDocument(const std::string& json);

/// \brief Reads and parses a document file.
Expected<HairstyleDocument> readDocument(const std::filesystem::path& path);

/// \brief Serialises every key of the document (defaults included), pretty-printed.
std::string formatDocument(const HairstyleDocument& document);

/// \brief Writes the document atomically (temp file in the same folder, then rename).
Expected<void> writeDocument(const HairstyleDocument& document, const std::filesystem::path& path);

}  // namespace hf
