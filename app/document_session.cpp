// SPDX-License-Identifier: GPL-3.0-or-later
#include "document_session.h"

#include <QCoreApplication>
#include <QCursor>
#include <QDir>
#include <QFileInfo>
#include <QGuiApplication>
#include <QSettings>
#include <QUndoStack>
#include <exception>
#include <utility>

#include "hf/io/document_io.h"
#include "hf/io/head_io.h"
#include "hf/io/strand_export.h"

#ifndef HF_DATA_DIR
#define HF_DATA_DIR ""
#endif

namespace hf::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kExampleStyle = "styles/fig10_straight.json";
constexpr const char* kRecentFilesKey = "recentFiles";

fs::path toPath(const QString& path) { return fs::path(path.toStdWString()); }
QString fromPath(const fs::path& path) { return QString::fromStdWString(path.wstring()); }

/// Where the example hairstyle may be: beside the executable (an installed or copied tree),
/// then the source tree the build came from.
QString findExample() {
  const QString app = QCoreApplication::applicationDirPath();
  const QStringList roots{app + "/data", app + "/../share/hairflow/data",
                          QString::fromUtf8(HF_DATA_DIR)};
  for (const QString& root : roots) {
    if (root.isEmpty()) continue;
    const QFileInfo file(QDir(root).filePath(kExampleStyle));
    if (file.isFile()) return file.absoluteFilePath();
  }
  return {};
}

bool isDocumentFile(const QString& path) {
  return QFileInfo(path).suffix().compare("json", Qt::CaseInsensitive) == 0;
}

}  // namespace

DocumentSession::DocumentSession(QObject* parent)
    : QObject(parent), undoStack_(new QUndoStack(this)) {}

DocumentSession::~DocumentSession() {
  // Commands call back into the session; drop them before its members go.
  undoStack_->clear();
}

QString DocumentSession::path() const { return fromPath(path_); }

QString DocumentSession::dialogFolder() const {
  return path_.empty() ? QString() : fromPath(baseDir_);
}

// --- Changes

void DocumentSession::install(const DocumentState& state) {
  // The command executor: nothing thrown here may reach the event loop.
  try {
    document_ = rebased(state, baseDir_).document;
  } catch (const std::exception& e) {
    emit error(tr("Could not apply the change: %1").arg(QString::fromUtf8(e.what())));
    return;
  }
  emit documentInstalled();
}

DocumentCommand::Apply DocumentSession::installer() {
  return [this](const DocumentState& s) { install(s); };
}

DocumentCommand* DocumentSession::command(const HairstyleDocument& after, const QString& text) {
  return new DocumentCommand(state(), {after, baseDir_}, text, installer());
}

void DocumentSession::push(const HairstyleDocument& after, const QString& text) {
  undoStack_->push(command(after, text));
}

void DocumentSession::pushParameterEdit(const HairstyleDocument& after) {
  undoStack_->push(makeParameterCommand(state(), {after, baseDir_}, installer()));
}

std::optional<HairstyleDocument> DocumentSession::withLoadedHead(const HairstyleDocument& document,
                                                                 const QString& meshFile,
                                                                 const fs::path& folder) {
  try {
    const QString absolute = QFileInfo(meshFile).absoluteFilePath();
    HairstyleDocument next = withHead(document, toPath(absolute), folder);
    // Read and checked first (core's head loading: the mesh, its scalp): a head that fails to
    // load never becomes the document's.
    const auto head = loadHead(next.head, folder);
    if (!head) {
      emit error(tr("Open head: %1").arg(QString::fromStdString(head.error().message)));
      return std::nullopt;
    }
    emit headRead(next.head, folder, *head);
    return next;
  } catch (const std::exception& e) {
    emit error(tr("Open head: %1").arg(QString::fromUtf8(e.what())));
    return std::nullopt;
  }
}

bool DocumentSession::setHeadMesh(const QString& meshFile) {
  const fs::path folder = path_.empty() ? fs::path() : baseDir_;
  const auto next = withLoadedHead(document_, meshFile, folder);
  if (!next) return false;
  push(*next, tr("Set head %1").arg(QFileInfo(meshFile).fileName()));
  emit headChanged();
  return true;
}

// --- Files

void DocumentSession::replace(const HairstyleDocument& document, const fs::path& baseDir,
                              const QString& path) {
  undoStack_->clear();
  path_ = toPath(path);
  baseDir_ = baseDir;
  emit documentReplacing();
  install({document, baseDir});
  undoStack_->setClean();
  emit pathChanged();
}

bool DocumentSession::openPath(const QString& path) {
  if (isDocumentFile(path)) return openDocument(path);
  // A head mesh on a new document: read and checked before the current document is replaced.
  const auto next = withLoadedHead(HairstyleDocument{}, path, {});
  if (!next) return false;
  newDocument();
  push(*next, tr("Set head %1").arg(QFileInfo(path).fileName()));
  emit headChanged();
  return true;
}

bool DocumentSession::openDocument(const QString& path) {
  try {
    const auto read = readDocument(toPath(path));
    if (!read) {
      emit fileError(tr("Open"), tr("Could not open %1:\n%2")
                                     .arg(QDir::toNativeSeparators(path),
                                          QString::fromStdString(read.error().message)));
      return false;
    }
    const QFileInfo info(path);
    replace(*read, toPath(info.absolutePath()), info.absoluteFilePath());
    addRecentFile(info.absoluteFilePath());
    emit status(tr("Opened %1").arg(info.fileName()), 4000);
    return true;
  } catch (const std::exception& e) {
    emit fileError(tr("Open"), tr("Could not open %1: %2").arg(path, QString::fromUtf8(e.what())));
    return false;
  }
}

void DocumentSession::openExample() {
  const QString example = findExample();
  if (!example.isEmpty()) {
    const auto read = readDocument(toPath(example));
    if (read) {
      replace(*read, toPath(QFileInfo(example).absolutePath()), QString());
      emit status(tr("Example hairstyle: straight hair (Fig. 10). Sketch curves to change it."),
                  8000);
      return;
    }
    emit error(tr("Example %1: %2").arg(example, QString::fromStdString(read.error().message)));
  }
  newDocument();
}

void DocumentSession::newDocument() { replace(HairstyleDocument{}, {}, QString()); }

bool DocumentSession::saveAs(const QString& path) {
  try {
    const QFileInfo info(path);
    const fs::path folder = toPath(info.absolutePath());
    const DocumentState saved = rebased(state(), folder);
    if (auto ok = writeDocument(saved.document, toPath(info.absoluteFilePath())); !ok) {
      emit fileError(tr("Save"), tr("Could not save %1:\n%2")
                                     .arg(QDir::toNativeSeparators(path),
                                          QString::fromStdString(ok.error().message)));
      return false;
    }
    // The same files, now named from the document's folder; the result on screen is unchanged.
    document_ = saved.document;
    baseDir_ = folder;
    path_ = toPath(info.absoluteFilePath());
    emit documentRebased();
    undoStack_->setClean();
    addRecentFile(info.absoluteFilePath());
    emit pathChanged();
    emit status(tr("Saved %1").arg(info.fileName()), 4000);
    return true;
  } catch (const std::exception& e) {
    emit fileError(tr("Save"), tr("Could not save %1: %2").arg(path, QString::fromUtf8(e.what())));
    return false;
  }
}

bool DocumentSession::exportStrands(const PipelineResult* result, const QString& path) {
  if (result == nullptr) {
    emit error(tr("Nothing to export yet: no hairstyle has been generated"));
    return false;
  }
  try {
    QGuiApplication::setOverrideCursor(Qt::WaitCursor);
    const auto ok = writeStrands(result->allStrands(), toPath(path));
    QGuiApplication::restoreOverrideCursor();
    if (!ok) {
      emit fileError(tr("Export strands"), QString::fromStdString(ok.error().message));
      return false;
    }
    emit status(tr("Exported strands to %1").arg(QFileInfo(path).fileName()), 4000);
    return true;
  } catch (const std::exception& e) {
    QGuiApplication::restoreOverrideCursor();
    emit fileError(tr("Export strands"), QString::fromUtf8(e.what()));
    return false;
  }
}

bool DocumentSession::exportField(const PipelineResult* result, const QString& path) {
  if (result == nullptr || !result->field) {
    emit error(tr("Nothing to export yet: no field has been computed"));
    return false;
  }
  try {
    const auto ok = writeField(*result->field, toPath(path));
    if (!ok) {
      emit fileError(tr("Export field"), QString::fromStdString(ok.error().message));
      return false;
    }
    emit status(tr("Exported the field to %1").arg(QFileInfo(path).fileName()), 4000);
    return true;
  } catch (const std::exception& e) {
    emit fileError(tr("Export field"), QString::fromUtf8(e.what()));
    return false;
  }
}

// --- Recent files

QStringList DocumentSession::recentFiles() const {
  return QSettings().value(kRecentFilesKey).toStringList();
}

void DocumentSession::clearRecentFiles() {
  QSettings().remove(kRecentFilesKey);
  emit recentFilesChanged();
}

void DocumentSession::addRecentFile(const QString& path) {
  QSettings settings;
  QStringList files = settings.value(kRecentFilesKey).toStringList();
  files.removeAll(path);
  files.prepend(path);
  while (files.size() > kMaxRecentFiles) files.removeLast();
  settings.setValue(kRecentFilesKey, files);
  emit recentFilesChanged();
}

}  // namespace hf::app
