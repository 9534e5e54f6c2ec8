// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <string>

#include "hf/document/hairstyle_document.h"
#include "hf/expected.h"
#include "hf/io/atomic_file.h"  // writeFileAtomically, for callers that found it here

namespace hf {

/// \brief Parses a hairstyle document from JSON text. Missing keys take their defaults, and
/// each parameter is checked against its range (the table of hf/document/parameters.h);
/// unknown keys are errors. Every error names the key path ("curves[1].points[3]") and what is
/// wrong, in one line; nothing is half-loaded. Then validateDocument's cross-key rules apply.
Expected<HairstyleDocument> parseDocument(const std::string& json);

/// \brief Reads and parses a document file (parseDocument); a missing, unreadable or
/// directory path is an error naming it.
Expected<HairstyleDocument> readDocument(const std::filesystem::path& path);

/// \brief Serialises every key of the document (defaults included), pretty-printed: each
/// point on one line, each edit on one line; parseDocument reads it back bit-identical.
std::string formatDocument(const HairstyleDocument& document);

/// \brief Writes `formatDocument(document)` to `path` with writeFileAtomically (a fsynced
/// temporary beside it, then a rename), so a failed save leaves the previous file as it was.
Expected<void> writeDocument(const HairstyleDocument& document, const std::filesystem::path& path);

}  // namespace hf
