// SPDX-License-Identifier: GPL-3.0-or-later
#include "commands.h"

#include <QHash>
#include <utility>

namespace hf::app {

DocumentCommand::DocumentCommand(DocumentState before, DocumentState after, const QString& text,
                                 Apply apply, std::string mergeKey)
    : QUndoCommand(text),
      before_(std::move(before)),
      after_(std::move(after)),
      apply_(std::move(apply)),
      mergeKey_(std::move(mergeKey)) {}

void DocumentCommand::undo() {
  if (apply_) apply_(before_);
  // QUndoStack deletes a command that is obsolete after its undo.
  if (discardOnUndo_) setObsolete(true);
}

void DocumentCommand::redo() {
  if (apply_) apply_(after_);
}

int DocumentCommand::id() const {
  if (mergeKey_.empty()) return -1;
  // Any non-negative value will do: mergeWith compares the keys themselves.
  return static_cast<int>(qHash(QString::fromStdString(mergeKey_)) & 0x3fffffffU);
}

bool DocumentCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = dynamic_cast<const DocumentCommand*>(other);
  if (!next || next->mergeKey_.empty() || next->mergeKey_ != mergeKey_) return false;
  after_ = next->after_;
  setObsolete(after_ == before_);
  return true;
}

DocumentCommand* makeParameterCommand(DocumentState before, DocumentState after,
                                      DocumentCommand::Apply apply) {
  const auto key = changedParameter(before.document, after.document);
  const QString text = key ? QStringLiteral("Set %1").arg(QString::fromStdString(*key))
                           : QStringLiteral("Change parameters");
  return new DocumentCommand(std::move(before), std::move(after), text, std::move(apply),
                             key.value_or(std::string{}));
}

}  // namespace hf::app
