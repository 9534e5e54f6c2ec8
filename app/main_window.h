// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QMainWindow>
#include <QString>
#include <memory>

#include "hf/document/hairstyle_document.h"
#include "hf/pipeline.h"
#include "teaching_tools.h"
#include "window_actions.h"

class QDockWidget;
class QMenu;
class QUndoStack;

namespace hf::widgets {
class CurvesPanel;
class EditsPanel;
class WispsPanel;
class HairViewport;
class InspectorPanel;
class LayersPanel;
class ParametersPanel;
class StatisticsPanel;
class TraceInspector;
enum class Tool;
}  // namespace hf::widgets

namespace hf::app {

class DocumentSession;
class EditIntents;
class FieldComparison;
class FileMenu;
class PipelineRunner;
class ResultPresenter;
class RunStatus;

// === Main window

/// \brief HairFlow's main window: one large `HairViewport`, dock panels (layers, curves,
/// parameters, inspector, statistics, edits, wisps, growth trace), menus, tool bars and a status bar.
///
/// It only assembles and wires. The document, its undo stack and its files are the
/// `DocumentSession`'s; the user's strokes, edits and panel requests become commands through
/// `EditIntents`; every installed document is handed to the `PipelineRunner`, whose results
/// the `ResultPresenter` puts on the viewport and panels; the layers panel drives the viewport
/// through `widgets::bindLayers`. Errors (a bad file, a stroke that misses the scalp, a
/// parameter out of range) are shown in the status bar, or in a dialog for file operations,
/// and the last good result stays on screen.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  /// \brief The window with an empty document (nothing generated yet); call `openExample`,
  /// `openPath` or `newDocument` to start. Restores the saved geometry and dock layout.
  explicit MainWindow(QWidget* parent = nullptr);
  /// \brief Drops the undo history; the runner's job is cancelled and awaited.
  ~MainWindow() override;

  // === Documents (no prompts: the menu actions ask about unsaved changes first)

  /// \brief Opens `path` as a `.json` document, or any other file as a head mesh on a new
  /// document (see `setHeadMesh`).
  bool openPath(const QString& path);
  /// \brief Reads the document at `path`, replacing the current one and clearing the undo
  /// history. On failure the current document stays and the error is shown.
  bool openDocument(const QString& path);
  /// \brief Starts on the example hairstyle (Fig. 10, straight hair) as an untitled document, or
  /// on an empty document on the built-in head when the example cannot be found or read.
  void openExample();
  /// \brief Replaces the document by an empty one on the built-in head.
  void newDocument();
  /// \brief Writes the document to `path` atomically; relative mesh paths are rewritten for its
  /// folder. On success `path` becomes the document's file and the undo stack is marked clean.
  bool saveDocumentAs(const QString& path);
  /// \brief Makes `meshFile` the head (undoable): relative to the document's folder when it has
  /// been saved, else absolute. The head is read and checked first: when it fails to load the
  /// error is shown and the document, its modified flag and the undo stack stay as they were.
  /// \returns whether the head was set.
  bool setHeadMesh(const QString& meshFile);
  /// \brief Writes the last result's strands (.vtp, .obj, .hair or .usda by extension).
  bool exportStrands(const QString& path);
  /// \brief Writes the last result's field as .vti.
  bool exportField(const QString& path);
  /// \brief Saves the viewport's frame as PNG.
  bool saveScreenshot(const QString& path);

  // === State, for the application and its tests

  /// \brief The document as edited (possibly newer than the result on screen).
  const HairstyleDocument& document() const noexcept;
  /// \brief The file the document was read from or saved to; empty when untitled.
  QString documentPath() const;
  /// \brief The result on screen (null before the first successful run).
  std::shared_ptr<const PipelineResult> lastResult() const;
  /// \brief The error shown in the status bar (empty when the last run succeeded).
  QString lastError() const { return lastError_; }
  /// \brief The central 3D view.
  widgets::HairViewport* viewport() const noexcept { return viewport_; }
  /// \brief Every document change, as `DocumentCommand`s.
  QUndoStack* undoStack() const noexcept;
  /// \brief Regenerates the document off the GUI thread.
  PipelineRunner* runner() const noexcept { return runner_; }
  /// \brief The document, its history and its files.
  DocumentSession* session() const noexcept { return session_; }
  /// \brief The reference strands and the fit to them (issue 11 §4).
  ReferenceFit* referenceFit() const noexcept { return teaching_.referenceFit; }
  /// \brief The reference actions' dialogs and the fit distances label.
  ReferenceMenu* referenceMenu() const noexcept { return teaching_.referenceMenu; }
  /// \brief The traced master and its step (issue 11 §2).
  TraceStepper* traceStepper() const noexcept { return teaching_.traceStepper; }
  /// \brief The Growth Trace dock's numbers.
  widgets::TraceInspector* traceInspector() const noexcept { return traceInspector_; }
  /// \brief The A/B view of the document's field against the other field method.
  FieldComparison* comparison() const noexcept { return comparison_; }
  /// \brief The dock panels.
  widgets::LayersPanel* layersPanel() const noexcept { return layersPanel_; }
  widgets::CurvesPanel* curvesPanel() const noexcept { return curvesPanel_; }
  widgets::ParametersPanel* parametersPanel() const noexcept { return parametersPanel_; }
  widgets::StatisticsPanel* statisticsPanel() const noexcept { return statisticsPanel_; }
  widgets::InspectorPanel* inspectorPanel() const noexcept { return inspectorPanel_; }
  widgets::EditsPanel* editsPanel() const noexcept { return editsPanel_; }
  widgets::WispsPanel* wispsPanel() const noexcept { return wispsPanel_; }

 protected:
  /// \brief Asks about unsaved changes, then saves the geometry and dock layout.
  void closeEvent(QCloseEvent* event) override;

 private:
  void createDocks();
  void applyDefaultDockSizes();
  void createMenus();
  void createViewMenu(QMenu* menu);
  void createToolBars();
  void connectActions();
  void connectSession();
  void connectRunner();
  void connectViewport();
  void connectPanels();
  void restoreSettings();
  void saveSettings() const;

  void onDocumentInstalled();
  void onResult(std::shared_ptr<const PipelineResult> result, const HairstyleDocument& document,
                double wallSeconds);
  void showPanel(QDockWidget* dock);
  void setTool(widgets::Tool tool);

  void updateTitle();
  void updateActions();
  void showError(const QString& message);
  void showFileError(const QString& title, const QString& message);
  void showStatus(const QString& message, int milliseconds);
  void clearError();

  DocumentSession* session_ = nullptr;
  PipelineRunner* runner_ = nullptr;
  ResultPresenter* presenter_ = nullptr;
  FieldComparison* comparison_ = nullptr;
  EditIntents* intents_ = nullptr;
  FileMenu* fileMenu_ = nullptr;
  TeachingTools teaching_;
  WindowActions actions_;
  QString lastError_;
  QByteArray defaultLayout_;

  widgets::HairViewport* viewport_ = nullptr;
  widgets::LayersPanel* layersPanel_ = nullptr;
  widgets::CurvesPanel* curvesPanel_ = nullptr;
  widgets::ParametersPanel* parametersPanel_ = nullptr;
  widgets::StatisticsPanel* statisticsPanel_ = nullptr;
  widgets::InspectorPanel* inspectorPanel_ = nullptr;
  widgets::EditsPanel* editsPanel_ = nullptr;
  widgets::WispsPanel* wispsPanel_ = nullptr;
  widgets::TraceInspector* traceInspector_ = nullptr;
  QDockWidget* layersDock_ = nullptr;
  QDockWidget* curvesDock_ = nullptr;
  QDockWidget* parametersDock_ = nullptr;
  QDockWidget* inspectorDock_ = nullptr;
  QDockWidget* statisticsDock_ = nullptr;
  QDockWidget* editsDock_ = nullptr;
  QDockWidget* wispsDock_ = nullptr;
  QDockWidget* traceDock_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;

  RunStatus* status_ = nullptr;
};

}  // namespace hf::app
