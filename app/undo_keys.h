// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QPointer>

class QAction;
class QWidget;

namespace hf::app {

// === Undo keys inside editable fields

/// \brief Makes the undo and redo keys undo and redo the document while a field inside `scope`
/// (the parameters panel's spin boxes) has focus, as the tool bar's Undo and Redo do, instead
/// of undoing the field's text: a text field takes those keys for itself before the window's
/// shortcuts see them.
///
/// An application event filter: a key press that reaches a widget inside `scope` and matches
/// `undo`'s or `redo`'s shortcuts triggers that action (when enabled) and is consumed.
class DocumentUndoKeys : public QObject {
  Q_OBJECT

 public:
  /// \brief Installs the filter on the application; removed when this object is destroyed.
  DocumentUndoKeys(QWidget* scope, QAction* undo, QAction* redo, QObject* parent = nullptr);

  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  QPointer<QWidget> scope_;
  QPointer<QAction> undo_;
  QPointer<QAction> redo_;
};

}  // namespace hf::app
