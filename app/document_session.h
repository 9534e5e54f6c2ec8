// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <filesystem>
#include <memory>
#include <optional>

#include "commands.h"
#include "hf/document/hairstyle_document.h"
#include "hf/pipeline.h"

class QUndoStack;

namespace hf::app {

// === Document session

/// \brief The document being edited, its file and folder, its undo history, and the file
/// operations on it: open, save, new, the head mesh, export, and the recent-files list.
///
/// The document is a value changed only through `DocumentCommand`s on `undoStack()`; every
/// command installs its state through `install`, which emits `documentInstalled` (the window
/// then refreshes its panels and regenerates). Nothing here shows a dialog: errors are emitted
/// as `error` (one line for the status bar) or `fileError` (a title and a message for a box),
/// progress as `status`. Every call that reaches core catches, so no exception leaves it.
class DocumentSession : public QObject {
  Q_OBJECT

 public:
  /// \brief An empty document (nothing installed yet) with an empty undo stack.
  explicit DocumentSession(QObject* parent = nullptr);
  /// \brief Drops the undo history first (its commands call back into the session).
  ~DocumentSession() override;

  /// \brief The document as edited.
  const HairstyleDocument& document() const noexcept { return document_; }
  /// \brief The folder the document's relative paths are resolved in (empty: working folder).
  const std::filesystem::path& baseDir() const noexcept { return baseDir_; }
  /// \brief The document with its folder (a command's before-state).
  DocumentState state() const { return {document_, baseDir_}; }
  /// \brief The file the document was read from or saved to; empty when untitled.
  QString path() const;
  /// \brief Whether the document has no file yet.
  bool untitled() const noexcept { return path_.empty(); }
  /// \brief The folder file dialogs start in: the document's, or empty when untitled.
  QString dialogFolder() const;
  /// \brief Every document change, as `DocumentCommand`s.
  QUndoStack* undoStack() const noexcept { return undoStack_; }

  // === Changes (undoable)

  /// \brief What a command calls to install its state (the session's command executor).
  DocumentCommand::Apply installer();
  /// \brief A command from the current state to `after` (not pushed).
  DocumentCommand* command(const HairstyleDocument& after, const QString& text);
  /// \brief Pushes the change to `after` as one undo step named `text`.
  void push(const HairstyleDocument& after, const QString& text);
  /// \brief Pushes a parameter edit (merging with the next edit of the same key).
  void pushParameterEdit(const HairstyleDocument& after);
  /// \brief Makes `meshFile` the head: relative to the document's folder when it has been
  /// saved, else absolute. The head is read and checked first: when it fails to load the error
  /// is emitted and the document, its modified flag and the undo stack stay as they were.
  bool setHeadMesh(const QString& meshFile);

  // === Files (not undoable: each replaces the document and clears the history)

  /// \brief Opens `path` as a `.json` document, or any other file as a head mesh on a new
  /// document.
  bool openPath(const QString& path);
  /// \brief Reads the document at `path`; on failure the current document stays.
  bool openDocument(const QString& path);
  /// \brief The example hairstyle (Fig. 10, straight hair) as an untitled document, or an empty
  /// document on the built-in head when the example cannot be found or read.
  void openExample();
  /// \brief An empty document on the built-in head.
  void newDocument();
  /// \brief Writes the document to `path` atomically; relative mesh paths are rewritten for its
  /// folder. On success `path` becomes the document's file and the undo stack is marked clean.
  bool saveAs(const QString& path);
  /// \brief Writes `result`'s strands (.vtp, .obj, .hair or .usda by extension).
  bool exportStrands(const PipelineResult* result, const QString& path);
  /// \brief Writes `result`'s field as .vti.
  bool exportField(const PipelineResult* result, const QString& path);

  // === Recent files (in QSettings, newest first)

  /// \brief The recent files, at most `kMaxRecentFiles`.
  QStringList recentFiles() const;
  /// \brief Empties the list.
  void clearRecentFiles();
  static constexpr int kMaxRecentFiles = 8;

 signals:
  /// \brief A state was installed (a command ran, a document was opened): refresh and run.
  void documentInstalled();
  /// \brief A document is about to replace the current one (open, new); the history is gone.
  void documentReplacing();
  /// \brief The document was saved under a new folder: the same files, renamed; no rerun.
  void documentRebased();
  /// \brief The head changed (the next result should be framed).
  void headChanged();
  /// \brief A head mesh was read and checked before becoming the document's (`head` is what
  /// `loadHead(spec, baseDir)` returned), emitted before the change is pushed: handed to the
  /// pipeline so that the run it starts does not read the mesh again.
  void headRead(const hf::HeadSpec& spec, const std::filesystem::path& baseDir,
                std::shared_ptr<const hf::HeadModel> head);
  /// \brief The file name changed (title).
  void pathChanged();
  /// \brief `recentFiles()` changed.
  void recentFilesChanged();
  /// \brief A one-line error for the status bar.
  void error(const QString& message);
  /// \brief A file operation failed: `message` may span lines.
  void fileError(const QString& title, const QString& message);
  /// \brief A passing message for the status bar.
  void status(const QString& message, int milliseconds);

 private:
  /// The command executor: the single place a document is installed.
  void install(const DocumentState& state);
  void replace(const HairstyleDocument& document, const std::filesystem::path& baseDir,
               const QString& path);
  /// `document` with head `meshFile` once that head has loaded; nullopt, the error emitted,
  /// when it does not.
  std::optional<HairstyleDocument> withLoadedHead(const HairstyleDocument& document,
                                                  const QString& meshFile,
                                                  const std::filesystem::path& folder);
  void addRecentFile(const QString& path);

  HairstyleDocument document_;
  std::filesystem::path baseDir_;
  std::filesystem::path path_;
  QUndoStack* undoStack_ = nullptr;
};

}  // namespace hf::app
