// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <QUndoCommand>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "hf/document/hairstyle_document.h"

namespace hf::app {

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
DocumentState rebased(const DocumentState& state, const std::filesystem::path& newBaseDir);

// === After-states of the edits the window offers

/// \brief `document` with `curve` appended.
HairstyleDocument withCurveAdded(const HairstyleDocument& document, HairCurve curve);
/// \brief `document` without curve `index`.
/// \pre `index < document.curves.size()`.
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

/// \brief The document key ("grid.cell", "wisps.deviation", ...) of the single parameter in
/// which `before` and `after` differ, or nullopt when none or several differ (curves and
/// edits are not parameters).
std::optional<std::string> changedParameter(const HairstyleDocument& before,
                                            const HairstyleDocument& after);

// === Undo commands

/// \brief One undoable change of the document: a snapshot before and after, applied through
/// `apply` (the window's single place that installs a document and regenerates).
///
/// Consecutive commands with the same non-empty `mergeKey` (a parameter's key) merge into one,
/// so dragging a spin box's arrows is a single undo step; a merge that returns to the original
/// document makes the command obsolete and Qt drops it.
class DocumentCommand : public QUndoCommand {
 public:
  /// \brief Installs a state in the application (the window's `applyState`).
  using Apply = std::function<void(const DocumentState&)>;

  /// \param text the undo menu's description ("Add straight curve").
  /// \param mergeKey commands with the same non-empty key merge; empty: never merge.
  DocumentCommand(DocumentState before, DocumentState after, const QString& text, Apply apply,
                  std::string mergeKey = {});

  /// \brief Applies the state before the change.
  void undo() override;
  /// \brief Applies the state after the change (also when first pushed).
  void redo() override;
  /// \brief A stable id per merge key, or -1 (no merging).
  int id() const override;
  /// \brief Takes `other`'s after-state when both edit the same key; obsolete when the merged
  /// command changes nothing.
  bool mergeWith(const QUndoCommand* other) override;

  /// \brief Makes the next undo the last: the command applies its before-state, then becomes
  /// obsolete so the stack deletes it (no redo). For a change that turned out not to apply.
  void discardOnUndo() noexcept { discardOnUndo_ = true; }

  /// \brief The state the command undoes to.
  const DocumentState& before() const noexcept { return before_; }
  /// \brief The state the command redoes to.
  const DocumentState& after() const noexcept { return after_; }

 private:
  DocumentState before_;
  DocumentState after_;
  Apply apply_;
  std::string mergeKey_;
  bool discardOnUndo_ = false;
};

/// \brief Builds the command for a parameter edit: the text names the key and the command
/// merges with the next edit of the same key. Several keys changed at once never merge.
DocumentCommand* makeParameterCommand(DocumentState before, DocumentState after,
                                      DocumentCommand::Apply apply);

}  // namespace hf::app
