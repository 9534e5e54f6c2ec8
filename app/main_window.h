// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QMainWindow>
#include <QString>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>

#include "commands.h"
#include "hf/document/hairstyle_document.h"
#include "hf/pipeline.h"
#include "hf/strands/curve_fidelity.h"

class QAction;
class QActionGroup;
class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;
class QTimer;
class QToolButton;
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
enum class Tool;
}  // namespace hf::widgets

namespace hf::app {

class PipelineRunner;

// === Main window

/// \brief HairFlow's main window: one large `HairViewport`, dock panels (layers, curves,
/// parameters, inspector, statistics, edits), menus, tool bars and a status bar.
///
/// It only wires things together. The document is a value held here and changed only through
/// `DocumentCommand`s on the undo stack; every change is handed to the `PipelineRunner`, whose
/// results go to the viewport and panels. Sketch strokes, parameter edits, curve deletion and
/// Open Head all become commands, and so do the wisp edits (§2.2: cut, curl, drag, regenerate)
/// drawn on the viewport's selection; an edit whose run reports that it could not apply is
/// undone again, with core's reason in the status bar. Errors from core (a bad file, a stroke
/// that misses the scalp, a parameter out of range) are shown in the status bar, or in a dialog
/// for file operations, and the last good result stays on screen.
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
  const HairstyleDocument& document() const noexcept { return document_; }
  /// \brief The file the document was read from or saved to; empty when untitled.
  QString documentPath() const;
  /// \brief The result on screen (null before the first successful run).
  std::shared_ptr<const PipelineResult> lastResult() const { return lastResult_; }
  /// \brief The error shown in the status bar (empty when the last run succeeded).
  QString lastError() const { return lastError_; }
  /// \brief The central 3D view.
  widgets::HairViewport* viewport() const noexcept { return viewport_; }
  /// \brief Every document change, as `DocumentCommand`s.
  QUndoStack* undoStack() const noexcept { return undoStack_; }
  /// \brief Regenerates the document off the GUI thread.
  PipelineRunner* runner() const noexcept { return runner_; }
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
  void createViewport();
  void createDocks();
  void applyDefaultDockSizes();
  void createActions();
  void createMenus();
  void createToolBars();
  /// Adds the tool actions to a menu or tool bar, a separator between sketch and edit tools.
  void addToolActions(QWidget* container) const;
  void createStatusBar();
  void connectPanels();
  void restoreSettings();
  void saveSettings() const;

  // The single place a document is installed and regenerated (the command executor).
  void applyState(const DocumentState& state);
  void pushDocument(const HairstyleDocument& after, const QString& text);
  void replaceDocument(const HairstyleDocument& document, const std::filesystem::path& baseDir,
                       const QString& path);

  void onStrokeDrawn(CurveType type, const Stroke& stroke, const std::optional<Stroke>& circle);
  /// Why a finished sketch stroke is refused (core's checkStroke / checkCircleStroke on the
  /// head on screen and the document's grid), or empty.
  QString strokeRefusal(CurveType type, bool circle, const Stroke& stroke) const;
  /// `document` with head `meshFile` once that head has loaded; nullopt, the error shown, when
  /// it does not.
  std::optional<HairstyleDocument> withLoadedHead(const HairstyleDocument& document,
                                                  const QString& meshFile,
                                                  const std::filesystem::path& folder);
  // Wisp edits (§2.2): each becomes a command; `pushEdit` remembers it until its run reports.
  void onEditStrokeDrawn(EditType type, const Stroke& stroke);
  void onRegenerateStrokeDrawn(const Stroke& stroke);
  void onDragFinished(std::int32_t wisp, std::int32_t node, const Eigen::Vector3d& translation);
  void pushEdit(WispEdit edit, const QString& text);
  /// Undoes the newest edit's command when the run of its document reports it not applied.
  void checkPendingEdit(const HairstyleDocument& document);
  void refreshEditsPanel();

  void onResult(std::shared_ptr<const PipelineResult> result, const HairstyleDocument& document,
                double wallSeconds);
  void onRunFailed(const QString& message);
  void onProgressTick();
  void refreshCurvesPanel();
  void setTool(widgets::Tool tool);

  // Menu actions (they may open dialogs).
  void newTriggered();
  void openTriggered();
  bool saveTriggered();
  bool saveAsTriggered();
  void openHeadTriggered();
  void exportStrandsTriggered();
  void exportFieldTriggered();
  void screenshotTriggered();
  void deleteCurveTriggered();
  void aboutTriggered();
  bool maybeSave();

  void addRecentFile(const QString& path);
  void updateRecentMenu();
  void updateTitle();
  void updateActions();
  void showError(const QString& message);
  void showFileError(const QString& title, const QString& message);
  void clearError();
  QString curveName(int index) const;

  HairstyleDocument document_;
  std::filesystem::path baseDir_;
  std::filesystem::path documentPath_;
  std::shared_ptr<const PipelineResult> lastResult_;
  std::vector<CurveFidelity> lastFidelity_;  ///< how well lastResult_ reproduced each curve
  HairstyleDocument resultDocument_;
  QString lastError_;
  bool frameNextResult_ = true;
  /// The document of the newest edit command, until its run says whether the edit applied.
  std::optional<HairstyleDocument> pendingEdit_;
  DocumentCommand* pendingCommand_ = nullptr;  ///< its command; compared, owned by the stack
  QByteArray defaultLayout_;

  widgets::HairViewport* viewport_ = nullptr;
  widgets::LayersPanel* layersPanel_ = nullptr;
  widgets::CurvesPanel* curvesPanel_ = nullptr;
  widgets::ParametersPanel* parametersPanel_ = nullptr;
  widgets::StatisticsPanel* statisticsPanel_ = nullptr;
  widgets::InspectorPanel* inspectorPanel_ = nullptr;
  widgets::EditsPanel* editsPanel_ = nullptr;
  widgets::WispsPanel* wispsPanel_ = nullptr;
  QDockWidget* layersDock_ = nullptr;
  QDockWidget* curvesDock_ = nullptr;
  QDockWidget* parametersDock_ = nullptr;
  QDockWidget* inspectorDock_ = nullptr;
  QDockWidget* statisticsDock_ = nullptr;
  QDockWidget* editsDock_ = nullptr;
  QDockWidget* wispsDock_ = nullptr;
  QUndoStack* undoStack_ = nullptr;
  PipelineRunner* runner_ = nullptr;

  QActionGroup* toolGroup_ = nullptr;
  QAction* newAction_ = nullptr;
  QAction* openAction_ = nullptr;
  QAction* saveAction_ = nullptr;
  QAction* saveAsAction_ = nullptr;
  QAction* openHeadAction_ = nullptr;
  QAction* exportStrandsAction_ = nullptr;
  QAction* exportFieldAction_ = nullptr;
  QAction* screenshotAction_ = nullptr;
  QAction* quitAction_ = nullptr;
  QAction* undoAction_ = nullptr;
  QAction* redoAction_ = nullptr;
  QAction* deleteCurveAction_ = nullptr;
  QAction* regenerateAction_ = nullptr;
  QAction* cancelAction_ = nullptr;
  QAction* aboutAction_ = nullptr;
  QList<QAction*> viewActions_;
  QMenu* recentMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;

  QLabel* errorLabel_ = nullptr;
  QLabel* summaryLabel_ = nullptr;
  QProgressBar* progressBar_ = nullptr;
  QToolButton* cancelButton_ = nullptr;
  QTimer* progressTimer_ = nullptr;
};

}  // namespace hf::app
