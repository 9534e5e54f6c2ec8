// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <QUndoCommand>
#include <functional>
#include <string>

#include "hf/document/document_changes.h"

namespace hf::app {

// The document states and the pure after-state helpers (DocumentState, rebased, withCurveAdded,
// ..., changedParameter) live in core: hf/document/document_changes.h.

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
