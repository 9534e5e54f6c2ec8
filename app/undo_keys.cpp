// SPDX-License-Identifier: GPL-3.0-or-later
#include "undo_keys.h"

#include <QAction>
#include <QCoreApplication>
#include <QEvent>
#include <QKeyEvent>
#include <QKeySequence>
#include <QWidget>

namespace hf::app {
namespace {

/// Whether `event` is one of `action`'s shortcuts.
bool matchesShortcut(const QKeyEvent& event, const QAction& action) {
  const QKeySequence pressed(static_cast<int>(event.modifiers()) | event.key());
  for (const QKeySequence& shortcut : action.shortcuts()) {
    if (shortcut.matches(pressed) == QKeySequence::ExactMatch) return true;
  }
  return false;
}

}  // namespace

DocumentUndoKeys::DocumentUndoKeys(QWidget* scope, QAction* undo, QAction* redo, QObject* parent)
    : QObject(parent), scope_(scope), undo_(undo), redo_(redo) {
  QCoreApplication::instance()->installEventFilter(this);
}

bool DocumentUndoKeys::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::KeyPress || !scope_ || !watched->isWidgetType()) return false;
  auto* widget = static_cast<QWidget*>(watched);
  if (widget != scope_ && !scope_->isAncestorOf(widget)) return false;
  const auto& key = static_cast<const QKeyEvent&>(*event);
  for (QAction* action : {undo_.data(), redo_.data()}) {
    if (action == nullptr || !matchesShortcut(key, *action)) continue;
    if (action->isEnabled()) action->trigger();
    event->accept();
    return true;
  }
  return false;
}

}  // namespace hf::app
