// SPDX-License-Identifier: GPL-3.0-or-later
#include "main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QGuiApplication>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <algorithm>
#include <cmath>
#include <exception>
#include <utility>
#include <vector>

#include "about_dialog.h"
#include "document_session.h"
#include "edit_intents.h"
#include "field_comparison.h"
#include "file_dialogs.h"
#include "file_menu.h"
#include "hf/widgets/curves_panel.h"
#include "hf/widgets/edits_panel.h"
#include "hf/widgets/hair_viewport.h"
#include "hf/widgets/layers_binding.h"
#include "hf/widgets/layers_panel.h"
#include "hf/widgets/parameters_panel.h"
#include "hf/widgets/statistics_panel.h"
#include "hf/widgets/trace_inspector.h"
#include "hf/widgets/wisps_panel.h"
#include "pipeline_runner.h"
#include "result_presenter.h"
#include "run_status.h"
#include "teaching_tools.h"
#include "tool_icons.h"
#include "undo_keys.h"

namespace hf::app {
namespace {

using widgets::Tool;

bool isEditTool(Tool tool) {
  return tool == Tool::Lasso || tool == Tool::Cut || tool == Tool::CurlEdit ||
         tool == Tool::Drag || tool == Tool::Regenerate;
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName("HairFlowMainWindow");
  setWindowIcon(toolIcon(Tool::Straight, palette()));
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks |
                 QMainWindow::AllowNestedDocks);
  session_ = new DocumentSession(this);
  runner_ = new PipelineRunner(this);
  viewport_ = new widgets::HairViewport(this);
  viewport_->setObjectName("viewport");
  viewport_->setMinimumSize(320, 240);
  setCentralWidget(viewport_);
  createDocks();
  comparison_ = new FieldComparison(*viewport_, *layersPanel_, this);
  actions_ = createWindowActions(this, session_->undoStack());
  curvesDock_->addAction(actions_.deleteCurve);  // Delete means a curve in the list and the view
  viewport_->addAction(actions_.deleteCurve);
  createMenus();
  createToolBars();
  status_ = new RunStatus(statusBar(), *runner_, actions_.cancel);
  presenter_ = new ResultPresenter(*session_,
                                   {viewport_, curvesPanel_, editsPanel_, wispsPanel_,
                                    statisticsPanel_, status_->summaryLabel(), layersPanel_},
                                   this);
  intents_ = new EditIntents(*session_, presenter_->shown(), this);
  fileMenu_ = new FileMenu(*session_, presenter_->shown(), this, recentMenu_);
  new DocumentUndoKeys(parametersPanel_, actions_.undo, actions_.redo, this);
  teaching_ = createTeachingTools(
      *session_, presenter_->shown(), actions_, viewport_, traceInspector_, traceDock_, this,
      {[this](const QString& m) { showError(m); },
       [this](const QString& title, const QString& m) { showFileError(title, m); },
       [this](const QString& m, int milliseconds) { showStatus(m, milliseconds); }});
  connectActions();
  connectSession();
  connectRunner();
  connectViewport();
  connectPanels();

  parametersPanel_->setDocument(session_->document());
  presenter_->refreshCurves();
  updateTitle();
  updateActions();
  defaultLayout_ = saveState();
  restoreSettings();
  setTool(Tool::Navigate);
}

MainWindow::~MainWindow() {
  // Commands call back into the session and the window; drop them while both are whole.
  session_->undoStack()->clear();
  teaching_.shutdown();
}

// --- Assembly

void MainWindow::createDocks() {
  auto dock = [this](const QString& title, const char* name, QWidget* content,
                     Qt::DockWidgetArea area, bool scroll) {
    auto* widget = new QDockWidget(title, this);
    widget->setObjectName(name);
    widget->setFeatures(QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetMovable |
                        QDockWidget::DockWidgetFloatable);
    if (scroll) {
      auto* area2 = new QScrollArea;
      area2->setWidget(content);
      area2->setWidgetResizable(true);
      area2->setFrameShape(QFrame::NoFrame);
      area2->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
      widget->setWidget(area2);
    } else {
      widget->setWidget(content);
    }
    addDockWidget(area, widget);
    return widget;
  };
  layersPanel_ = new widgets::LayersPanel;
  curvesPanel_ = new widgets::CurvesPanel;
  parametersPanel_ = new widgets::ParametersPanel;
  inspectorPanel_ = new widgets::InspectorPanel;
  statisticsPanel_ = new widgets::StatisticsPanel;
  editsPanel_ = new widgets::EditsPanel;
  wispsPanel_ = new widgets::WispsPanel;
  traceInspector_ = new widgets::TraceInspector;
  layersDock_ = dock(tr("Layers"), "layersDock", layersPanel_, Qt::LeftDockWidgetArea, true);
  curvesDock_ = dock(tr("Curves"), "curvesDock", curvesPanel_, Qt::LeftDockWidgetArea, false);
  parametersDock_ =
      dock(tr("Parameters"), "parametersDock", parametersPanel_, Qt::RightDockWidgetArea, false);
  statisticsDock_ =
      dock(tr("Statistics"), "statisticsDock", statisticsPanel_, Qt::RightDockWidgetArea, true);
  inspectorDock_ =
      dock(tr("Inspector"), "inspectorDock", inspectorPanel_, Qt::RightDockWidgetArea, true);
  editsDock_ = dock(tr("Edits"), "editsDock", editsPanel_, Qt::RightDockWidgetArea, false);
  wispsDock_ = dock(tr("Wisps"), "wispsDock", wispsPanel_, Qt::RightDockWidgetArea, false);
  traceDock_ =
      dock(tr("Growth Trace"), "traceDock", traceInspector_, Qt::RightDockWidgetArea, true);
  splitDockWidget(layersDock_, curvesDock_, Qt::Vertical);
  splitDockWidget(parametersDock_, statisticsDock_, Qt::Vertical);
  tabifyDockWidget(statisticsDock_, inspectorDock_);
  tabifyDockWidget(inspectorDock_, editsDock_);
  tabifyDockWidget(editsDock_, wispsDock_);
  tabifyDockWidget(wispsDock_, traceDock_);
  statisticsDock_->raise();
}

void MainWindow::applyDefaultDockSizes() {
  // Side panels about as wide as their forms, the viewport takes the rest.
  resizeDocks({layersDock_, parametersDock_}, {290, 350}, Qt::Horizontal);
  const int height = std::max(600, this->height() - 120);
  resizeDocks({layersDock_, curvesDock_}, {height * 58 / 100, height * 42 / 100}, Qt::Vertical);
  resizeDocks({parametersDock_, statisticsDock_}, {height * 60 / 100, height * 40 / 100},
              Qt::Vertical);
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(actions_.newDocument);
  file->addAction(actions_.open);
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  file->addAction(actions_.save);
  file->addAction(actions_.saveAs);
  file->addSeparator();
  file->addAction(actions_.openHead);
  file->addSeparator();
  addReferenceActions(actions_, file);
  file->addAction(actions_.exportStrands);
  file->addAction(actions_.exportField);
  file->addAction(actions_.screenshot);
  file->addSeparator();
  file->addAction(actions_.quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addAction(actions_.undo);
  edit->addAction(actions_.redo);
  edit->addSeparator();
  edit->addAction(actions_.deleteCurve);
  edit->addSeparator();
  edit->addAction(actions_.regenerate);
  edit->addAction(actions_.cancel);

  QMenu* tools = menuBar()->addMenu(tr("&Tools"));
  addToolActions(actions_, tools);

  addTraceActions(actions_, menuBar()->addMenu(tr("T&race")));
  viewMenu_ = menuBar()->addMenu(tr("&View"));
  createViewMenu(viewMenu_);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(actions_.about);
  help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::createViewMenu(QMenu* menu) {
  for (QAction* action : actions_.views) {
    if (action == actions_.views.back()) menu->addSeparator();
    menu->addAction(action);
  }
  menu->addSeparator();
  comparison_->addActions(menu);
  menu->addSeparator();
  QMenu* panels = menu->addMenu(tr("&Panels"));
  for (QDockWidget* dock : {layersDock_, curvesDock_, parametersDock_, inspectorDock_,
                            statisticsDock_, editsDock_, wispsDock_, traceDock_}) {
    panels->addAction(dock->toggleViewAction());
  }
  panels->addSeparator();
  QAction* resetLayout = panels->addAction(tr("&Reset Layout"));
  resetLayout->setObjectName("action.resetLayout");
  connect(resetLayout, &QAction::triggered, this, [this] {
    restoreState(defaultLayout_);
    applyDefaultDockSizes();
  });
}

void MainWindow::createToolBars() {
  QToolBar* file = addToolBar(tr("File"));
  file->setObjectName("fileToolBar");
  file->addAction(actions_.newDocument);
  file->addAction(actions_.open);
  file->addAction(actions_.save);
  file->addSeparator();
  file->addAction(actions_.undo);
  file->addAction(actions_.redo);

  QToolBar* tools = addToolBar(tr("Tools"));
  tools->setObjectName("toolsToolBar");
  tools->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  addToolActions(actions_, tools);

  QToolBar* views = addToolBar(tr("Views"));
  views->setObjectName("viewsToolBar");
  views->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  views->addActions(actions_.views);

  QMenu* toolbars = viewMenu_->addMenu(tr("&Tool Bars"));
  for (QToolBar* bar : {file, tools, views}) {
    bar->setIconSize(QSize(22, 22));
    toolbars->addAction(bar->toggleViewAction());
  }
}

// --- Wiring

void MainWindow::connectActions() {
  const WindowActions& a = actions_;
  connect(a.newDocument, &QAction::triggered, fileMenu_, &FileMenu::newDocument);
  connect(a.open, &QAction::triggered, fileMenu_, &FileMenu::open);
  connect(a.save, &QAction::triggered, fileMenu_, [this] { fileMenu_->save(); });
  connect(a.saveAs, &QAction::triggered, fileMenu_, [this] { fileMenu_->saveAs(); });
  connect(a.openHead, &QAction::triggered, fileMenu_, &FileMenu::openHead);
  connect(a.exportStrands, &QAction::triggered, fileMenu_, &FileMenu::exportStrands);
  connect(a.exportField, &QAction::triggered, fileMenu_, &FileMenu::exportField);
  connect(a.screenshot, &QAction::triggered, this, [this] {
    if (const QString path = askScreenshotFile(this); !path.isEmpty()) saveScreenshot(path);
  });
  connect(a.quit, &QAction::triggered, this, &QWidget::close);
  connect(a.deleteCurve, &QAction::triggered, this,
          [this] { intents_->removeCurve(curvesPanel_->currentCurve()); });
  connect(a.regenerate, &QAction::triggered, this,
          [this] { runner_->submit(session_->document(), session_->baseDir()); });
  connect(a.cancel, &QAction::triggered, this, [this] {
    // Esc first drops a half-drawn sketch, then cancels the generation.
    if (viewport_->sketching()) {
      viewport_->cancelSketch();
    } else {
      runner_->cancel();
    }
  });
  connect(a.about, &QAction::triggered, this, [this] { showAboutDialog(this); });
  for (QAction* action : a.tools->actions()) {
    const auto tool = static_cast<Tool>(action->data().toInt());
    connect(action, &QAction::triggered, this, [this, tool] { setTool(tool); });
  }
  for (QAction* action : a.views) {
    const QString name = action->data().toString();
    connect(action, &QAction::triggered, this, [this, name] {
      if (name == "reset") {
        viewport_->resetCamera();
      } else {
        viewport_->setView(name);
      }
    });
  }
}

void MainWindow::connectSession() {
  connect(session_, &DocumentSession::documentInstalled, this, &MainWindow::onDocumentInstalled);
  connect(session_, &DocumentSession::documentReplacing, this, [this] {
    presenter_->frameNextResult();
    curvesPanel_->setCurves({}, {});
    inspectorPanel_->clear();
  });
  connect(session_, &DocumentSession::documentRebased, this,
          [this] { parametersPanel_->setDocument(session_->document()); });
  connect(session_, &DocumentSession::headChanged, this, [this] { presenter_->frameNextResult(); });
  connect(session_, &DocumentSession::headRead, runner_, &PipelineRunner::adoptHead);
  connect(session_, &DocumentSession::pathChanged, this, &MainWindow::updateTitle);
  connect(session_, &DocumentSession::error, this, &MainWindow::showError);
  connect(session_, &DocumentSession::fileError, this, &MainWindow::showFileError);
  connect(session_, &DocumentSession::status, this, &MainWindow::showStatus);
  connect(session_->undoStack(), &QUndoStack::cleanChanged, this, [this](bool) { updateTitle(); });
  connect(intents_, &EditIntents::refused, this, &MainWindow::showError);
  connect(intents_, &EditIntents::accepted, this, &MainWindow::clearError);
  connect(intents_, &EditIntents::status, this, &MainWindow::showStatus);
  connect(comparison_, &FieldComparison::status, this, &MainWindow::showStatus);
}

void MainWindow::connectRunner() {
  connect(runner_, &PipelineRunner::resultReady, this, &MainWindow::onResult);
  connect(runner_, &PipelineRunner::failed, this, [this](const QString& message) {
    showError(lastResult() ? tr("%1 — showing the last good result").arg(message) : message);
  });
  connect(runner_, &PipelineRunner::cancelled, this, [this] {
    statusBar()->showMessage(tr("Generation cancelled; showing the last result"), 4000);
  });
  connect(runner_, &PipelineRunner::busyChanged, this, [this](bool busy) {
    actions_.cancel->setEnabled(busy);
    status_->setBusy(busy);
    // Its run failed or was cancelled: no result erases the stroke drawn for it.
    if (!busy) viewport_->clearPendingStroke();
  });
}

void MainWindow::connectViewport() {
  using widgets::HairViewport;
  connect(viewport_, &HairViewport::strokeDrawn, intents_, &EditIntents::addCurve);
  viewport_->setStrokeCheck([this](CurveType type, bool circle, const Stroke& stroke) {
    return intents_->strokeRefusal(type, circle, stroke);
  });
  connect(viewport_, &HairViewport::strokeRefused, this, &MainWindow::showError);
  connect(viewport_, &HairViewport::probed, this, [this](const FieldProbe& probe) {
    inspectorPanel_->showProbe(probe,
                               probe.curve >= 0 ? intents_->curveName(probe.curve) : QString());
    showPanel(inspectorDock_);
    statusBar()->showMessage(probe.insideGrid ? tr("|v| = %1 at (%2, %3, %4)")
                                                    .arg(probe.magnitude, 0, 'f', 4)
                                                    .arg(probe.position.x(), 0, 'f', 3)
                                                    .arg(probe.position.y(), 0, 'f', 3)
                                                    .arg(probe.position.z(), 0, 'f', 3)
                                              : tr("Outside the field grid"),
                             5000);
  });
  connect(viewport_, &HairViewport::strandPicked, this,
          [this](const widgets::StrandReport& report) {
            inspectorPanel_->showStrand(report);
            showPanel(inspectorDock_);
          });
  connect(viewport_, &HairViewport::statusMessage, this,
          [this](const QString& message) { statusBar()->showMessage(message, 5000); });
  connect(viewport_, &HairViewport::frameRendered, statisticsPanel_,
          &widgets::StatisticsPanel::setFrameTime);
  // Wisp edits (§2.2) are drawn on the viewport's selection.
  connect(viewport_, &HairViewport::editStrokeDrawn, this, [this](EditType type, const Stroke& s) {
    intents_->addEdit(type, s, viewport_->selection());
  });
  connect(viewport_, &HairViewport::regenerateStrokeDrawn, this,
          [this](const Stroke& s) { intents_->addRegenerate(s, viewport_->selection()); });
  connect(viewport_, &HairViewport::dragFinished, this,
          [this](std::int32_t wisp, std::int32_t node, const Eigen::Vector3d& translation) {
            intents_->addDrag(wisp, node, translation, viewport_->selection());
          });
  connect(viewport_, &HairViewport::selectionChanged, this,
          [this](const std::vector<std::int32_t>& wisps) {
            editsPanel_->setSelection(wisps);
            wispsPanel_->setSelection(wisps);
          });
}

void MainWindow::connectPanels() {
  // Layers: view state only, never the document.
  widgets::bindLayers(*layersPanel_, *viewport_);
  widgets::bindFillLayerPlot(*layersPanel_, *statisticsPanel_);
  // Curves: selection and hiding are view state; deletion is a command.
  connect(curvesPanel_, &widgets::CurvesPanel::currentCurveChanged, this, [this](int index) {
    const auto result = lastResult();
    const bool generated = result && result->curves && index >= 0 &&
                           index < static_cast<int>(result->curves->size());
    viewport_->highlightCurve(generated ? index : -1);
    updateActions();
  });
  connect(curvesPanel_, &widgets::CurvesPanel::curveHiddenChanged, viewport_,
          &widgets::HairViewport::setCurveHidden);
  connect(curvesPanel_, &widgets::CurvesPanel::deleteRequested, intents_,
          &EditIntents::removeCurve);
  // Parameters: every edit is a (merging) command.
  connect(parametersPanel_, &widgets::ParametersPanel::documentEdited, intents_,
          &EditIntents::editParameters);
  connect(parametersPanel_, &widgets::ParametersPanel::openHeadRequested, fileMenu_,
          &FileMenu::openHead);
  // Wisps and edits: the selection is view state; the edit list is changed by commands.
  auto select = [this](const std::vector<std::int32_t>& wisps, const QString& what) {
    try {
      viewport_->setSelection(wisps);
    } catch (const std::exception& e) {
      showError(tr("%1: %2").arg(what, QString::fromUtf8(e.what())));
    }
  };
  connect(wispsPanel_, &widgets::WispsPanel::selectionRequested, this,
          [select](const std::vector<std::int32_t>& wisps) { select(wisps, tr("Select wisps")); });
  connect(wispsPanel_, &widgets::WispsPanel::wispActivated, this, [this](std::int32_t wisp) {
    if (auto framed = viewport_->scene().frameWisp(wisp); !framed) {
      showError(QString::fromStdString(framed.error().message));
      return;
    }
    viewport_->renderNow();
  });
  connect(editsPanel_, &widgets::EditsPanel::selectionClearRequested, this,
          [select] { select({}, tr("Clear selection")); });
  connect(editsPanel_, &widgets::EditsPanel::editSelected, this, [this, select](int index) {
    const auto& edits = session_->document().edits;
    if (index < 0 || index >= static_cast<int>(edits.size())) return;
    select(edits[static_cast<std::size_t>(index)].wisps, tr("Select edit"));
  });
  connect(editsPanel_, &widgets::EditsPanel::editEnabledToggled, intents_,
          &EditIntents::setEditEnabled);
  connect(editsPanel_, &widgets::EditsPanel::editRemoveRequested, intents_,
          &EditIntents::removeEdit);
  connect(editsPanel_, &widgets::EditsPanel::editMoveRequested, intents_, &EditIntents::moveEdit);
}

// --- Documents and results

void MainWindow::onDocumentInstalled() {
  // After every command: nothing thrown here may reach the event loop.
  try {
    parametersPanel_->setDocument(session_->document());
    presenter_->refreshCurves();
    presenter_->refreshEdits();
    runner_->submit(session_->document(), session_->baseDir());
    updateTitle();
    updateActions();
  } catch (const std::exception& e) {
    showError(tr("Could not apply the change: %1").arg(QString::fromUtf8(e.what())));
  }
}

void MainWindow::onResult(std::shared_ptr<const PipelineResult> result,
                          const HairstyleDocument& document, double wallSeconds) {
  try {
    presenter_->present(std::move(result), document, wallSeconds);
    comparison_->setResult(lastResult(), document, session_->baseDir());
    if (document == session_->document()) clearError();
    updateActions();
    intents_->resultShown(document);
    teaching_.resultShown(document, lastResult());
  } catch (const std::exception& e) {
    showError(tr("Could not show the result: %1").arg(QString::fromUtf8(e.what())));
  }
}

void MainWindow::showPanel(QDockWidget* dock) {
  dock->show();
  dock->raise();
}

void MainWindow::setTool(Tool tool) {
  viewport_->setTool(tool);
  for (QAction* action : actions_.tools->actions()) {
    if (action->data().toInt() == static_cast<int>(tool)) action->setChecked(true);
  }
  statusBar()->showMessage(toolHint(tool), 6000);
  if (isEditTool(tool)) showPanel(editsDock_);
}

// --- The application's calls (forwarded to the session)

bool MainWindow::openPath(const QString& path) { return session_->openPath(path); }
bool MainWindow::openDocument(const QString& path) { return session_->openDocument(path); }
void MainWindow::openExample() { session_->openExample(); }
void MainWindow::newDocument() { session_->newDocument(); }
bool MainWindow::saveDocumentAs(const QString& path) { return session_->saveAs(path); }
bool MainWindow::setHeadMesh(const QString& meshFile) { return session_->setHeadMesh(meshFile); }
bool MainWindow::exportStrands(const QString& path) {
  return session_->exportStrands(lastResult().get(), path);
}
bool MainWindow::exportField(const QString& path) {
  return session_->exportField(lastResult().get(), path);
}
const HairstyleDocument& MainWindow::document() const noexcept { return session_->document(); }
QString MainWindow::documentPath() const { return session_->path(); }
std::shared_ptr<const PipelineResult> MainWindow::lastResult() const {
  return presenter_->shown().result;
}
QUndoStack* MainWindow::undoStack() const noexcept { return session_->undoStack(); }

bool MainWindow::saveScreenshot(const QString& path) {
  const QImage image = viewport_->grabFrame();
  if (image.isNull() || !image.save(path, "PNG")) {
    showFileError(tr("Save screenshot"),
                  tr("Could not write %1").arg(QDir::toNativeSeparators(path)));
    return false;
  }
  statusBar()->showMessage(tr("Saved screenshot %1 (%2 × %3)")
                               .arg(QFileInfo(path).fileName())
                               .arg(image.width())
                               .arg(image.height()),
                           4000);
  return true;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!fileMenu_->maybeSave()) {
    event->ignore();
    return;
  }
  runner_->cancel();
  saveSettings();
  event->accept();
}

// --- Settings, title and messages

void MainWindow::restoreSettings() {
  QSettings settings;
  const QByteArray geometry = settings.value("window/geometry").toByteArray();
  if (geometry.isEmpty() || !restoreGeometry(geometry)) {
    const QRect screen = QGuiApplication::primaryScreen()
                             ? QGuiApplication::primaryScreen()->availableGeometry()
                             : QRect(0, 0, 1600, 1000);
    resize(std::min(2200, screen.width() * 9 / 10), std::min(1400, screen.height() * 9 / 10));
  }
  const QByteArray state = settings.value("window/state").toByteArray();
  if (state.isEmpty() || !restoreState(state)) {
    // Dock sizes take once the window is laid out.
    QTimer::singleShot(0, this, &MainWindow::applyDefaultDockSizes);
  }
}

void MainWindow::saveSettings() const {
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
}

void MainWindow::updateTitle() {
  const QString name = session_->untitled() ? tr("Untitled") : QFileInfo(documentPath()).fileName();
  setWindowTitle(QStringLiteral("%1[*] — HairFlow").arg(name));
  setWindowModified(!session_->undoStack()->isClean());
}

void MainWindow::updateActions() {
  const auto result = lastResult();
  actions_.exportStrands->setEnabled(result != nullptr);
  actions_.exportField->setEnabled(result != nullptr && result->field);
  actions_.screenshot->setEnabled(true);
  actions_.deleteCurve->setEnabled(curvesPanel_->currentCurve() >= 0);
}

void MainWindow::showError(const QString& message) {
  lastError_ = message;
  if (viewport_ != nullptr) viewport_->clearPendingStroke();
  status_->showError(message);
}

void MainWindow::showFileError(const QString& title, const QString& message) {
  showError(QString(message).replace('\n', ' '));
  // Window-modal but not blocking: no nested event loop, so nothing waits on the dialog.
  auto* box = new QMessageBox(QMessageBox::Warning, title, message, QMessageBox::Ok, this);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setWindowModality(Qt::WindowModal);
  box->open();
}

void MainWindow::showStatus(const QString& message, int milliseconds) {
  statusBar()->showMessage(message, milliseconds);
}

void MainWindow::clearError() {
  lastError_.clear();
  status_->clearError();
}

}  // namespace hf::app
