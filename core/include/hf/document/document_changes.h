// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "hf/document/hairstyle_document.h"

namespace hf {

// === Document states

/// \brief A document together with the folder its relative paths (head and scalp meshes) are
/// resolved in, so an undo after "Save As" into another folder still finds the same files.
struct DocumentState {
  HairstyleDocument document;     ///< the user's intent
  std::filesystem::path baseDir;  ///< folder of relative mesh paths; empty: the working folder
  bool operator==(const DocumentState&) const = default;
};

/// \brief Rewrites the relative mesh paths of `state` so they name the same files from
/// `newBaseDir` (relative when possible, else absolute). Absolute and empty paths are kept.
/// Relative folders are taken from the working folder; nothing is read from disk.
DocumentState rebased(const DocumentState& state, const std::filesystem::path& newBaseDir);

// === After-states of the edits a user makes: each returns a changed copy

/// \brief `document` with `curve` appended.
HairstyleDocument withCurveAdded(const HairstyleDocument& document, HairCurve curve);
/// \brief `document` without curve `index` (unchanged when out of range).
HairstyleDocument withCurveRemoved(const HairstyleDocument& document, std::size_t index);
/// \brief `document` whose head is the mesh file `meshFile`, named relative to `baseDir` when
/// `baseDir` is not empty and the file lies on the same root, else absolutely. The scale is
/// reset to 1 (the importer's metres) and a separate scalp mesh is dropped.
HairstyleDocument withHead(const HairstyleDocument& document, const std::filesystem::path& meshFile,
                           const std::filesystem::path& baseDir);

/// \brief `document` with `edit` appended to its edit list.
HairstyleDocument withEditAdded(const HairstyleDocument& document, WispEdit edit);
/// \brief `document` without edit `index` (unchanged when out of range).
HairstyleDocument withEditRemoved(const HairstyleDocument& document, std::size_t index);
/// \brief `document` whose edit `from` is moved to position `to` (unchanged when either is out
/// of range).
HairstyleDocument withEditMoved(const HairstyleDocument& document, std::size_t from,
                                std::size_t to);
/// \brief `document` with edit `index` enabled or disabled (unchanged when out of range).
HairstyleDocument withEditEnabled(const HairstyleDocument& document, std::size_t index,
                                  bool enabled);

/// \brief The key ("grid.cell", "wisps.deviation", ...) of the single parameter of the table
/// (hf/document/parameters.h) in which `before` and `after` differ, or nullopt when none or
/// several differ, or when curves or edits differ (they are not parameters).
std::optional<std::string> changedParameter(const HairstyleDocument& before,
                                            const HairstyleDocument& after);

}  // namespace hf
