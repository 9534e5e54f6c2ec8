// SPDX-License-Identifier: GPL-3.0-or-later
#include "file_menu.h"

#include <QAction>
#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <QUndoStack>

#include "document_session.h"
#include "file_dialogs.h"
#include "result_presenter.h"

namespace hf::app {
FileMenu::FileMenu(DocumentSession& session, const ShownResult& shown, QWidget* window,
                   QMenu* recentMenu)
    : QObject(window), session_(session), shown_(shown), window_(window), recentMenu_(recentMenu) {
  connect(&session_, &DocumentSession::recentFilesChanged, this, &FileMenu::updateRecentMenu);
  updateRecentMenu();
}

bool FileMenu::maybeSave() {
  if (session_.undoStack()->isClean()) return true;
  switch (askAboutUnsavedChanges(window_)) {
    case UnsavedAnswer::Save:
      return save();
    case UnsavedAnswer::Discard:
      return true;
    case UnsavedAnswer::Cancel:
      return false;
  }
  return false;
}

void FileMenu::newDocument() {
  if (maybeSave()) session_.newDocument();
}

void FileMenu::open() {
  if (!maybeSave()) return;
  const QString path = askDocumentToOpen(window_, session_.dialogFolder());
  if (!path.isEmpty()) session_.openDocument(path);
}

bool FileMenu::save() {
  if (session_.untitled()) return saveAs();
  return session_.saveAs(session_.path());
}

bool FileMenu::saveAs() {
  const QString start =
      session_.untitled() ? QDir::homePath() + "/untitled.hairflow.json" : session_.path();
  const QString path = askDocumentToSave(window_, start);
  if (path.isEmpty()) return false;
  return session_.saveAs(path);
}

void FileMenu::openHead() {
  const QString path = askHeadMesh(window_, session_.dialogFolder());
  if (!path.isEmpty()) session_.setHeadMesh(path);
}

QString FileMenu::exportStart(const char* fallback, const char* suffix) const {
  if (session_.untitled()) return QDir::homePath() + "/" + QString::fromLatin1(fallback);
  const QFileInfo info(session_.path());
  return QDir(info.absolutePath()).filePath(info.completeBaseName()) + QString::fromLatin1(suffix);
}

void FileMenu::exportStrands() {
  const QString path = askStrandsFile(window_, exportStart("strands.vtp", ".vtp"));
  if (!path.isEmpty()) session_.exportStrands(shown_.result.get(), path);
}

void FileMenu::exportField() {
  const QString path = askFieldFile(window_, exportStart("field.vti", ".vti"));
  if (!path.isEmpty()) session_.exportField(shown_.result.get(), path);
}

void FileMenu::updateRecentMenu() {
  recentMenu_->clear();
  const QStringList files = session_.recentFiles();
  int number = 1;
  for (const QString& file : files) {
    QAction* action = recentMenu_->addAction(
        QStringLiteral("&%1 %2").arg(number++).arg(QFileInfo(file).fileName()));
    action->setToolTip(file);
    action->setStatusTip(QDir::toNativeSeparators(file));
    connect(action, &QAction::triggered, this, [this, file] {
      if (maybeSave()) session_.openDocument(file);
    });
  }
  if (!files.isEmpty()) recentMenu_->addSeparator();
  QAction* clear =
      recentMenu_->addAction(tr("Clear Menu"), this, [this] { session_.clearRecentFiles(); });
  clear->setEnabled(!files.isEmpty());
}

}  // namespace hf::app
