// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QString>
#include <functional>

class QMenu;
class QWidget;

namespace hf::app {

class DocumentSession;
struct ShownResult;

// === The File menu's dialogs

/// \brief What the File menu's items do: ask (a file dialog, or whether to save unsaved
/// changes), then call the session. Also fills the Open Recent menu from the session's list.
class FileMenu : public QObject {
  Q_OBJECT

 public:
  /// \brief Dialogs over `window` for `session`; exports write `shown`'s result.
  /// `recentMenu` is refilled whenever the recent files change.
  FileMenu(DocumentSession& session, const ShownResult& shown, QWidget* window, QMenu* recentMenu);

  /// \brief Asks about unsaved changes (Save saves); whether the caller may go on.
  bool maybeSave();
  /// \brief New: an empty document, after `maybeSave`.
  void newDocument();
  /// \brief Open…: a document chosen in a dialog, after `maybeSave`.
  void open();
  /// \brief Save: to the document's file, or Save As when untitled.
  bool save();
  /// \brief Save As…: to a file chosen in a dialog.
  bool saveAs();
  /// \brief Open Head…: a head mesh chosen in a dialog.
  void openHead();
  /// \brief Export Strands…, next to the document (or in the home folder).
  void exportStrands();
  /// \brief Export Field…, next to the document (or in the home folder).
  void exportField();
  /// \brief Refills the Open Recent menu.
  void updateRecentMenu();

 private:
  /// The document's path with `suffix` for its extension, or `fallback` in the home folder.
  QString exportStart(const char* fallback, const char* suffix) const;

  DocumentSession& session_;
  const ShownResult& shown_;
  QWidget* window_;
  QMenu* recentMenu_;
};

}  // namespace hf::app
