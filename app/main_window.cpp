// SPDX-License-Identifier: GPL-3.0-or-later
#include "main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QCoreApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QLabel>
#include <QLocale>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QPainterPath>
#include <QProgressBar>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QTextBrowser>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <exception>
#include <new>
#include <utility>
#include <vector>

#include "hf/constraints/curve_geometry.h"
#include "hf/exception.h"
#include "hf/io/report.h"
#include "hf/io/document_io.h"
#include "hf/io/head_io.h"
#include "hf/io/strand_export.h"
#include "hf/widgets/curves_panel.h"
#include "hf/widgets/edits_panel.h"
#include "hf/widgets/wisps_panel.h"
#include "hf/widgets/hair_viewport.h"
#include "hf/widgets/layers_panel.h"
#include "hf/widgets/parameters_panel.h"
#include "hf/widgets/statistics_panel.h"
#include "pipeline_runner.h"

#ifndef HF_DATA_DIR
#define HF_DATA_DIR ""
#endif
#ifndef HF_VERSION
#define HF_VERSION "0.0.0"
#endif

namespace hf::app {
namespace {

namespace fs = std::filesystem;
using widgets::Tool;

constexpr int kMaxRecentFiles = 8;
constexpr int kProgressDelayMs = 300;  // runs shorter than this never show a progress bar
constexpr const char* kExampleStyle = "styles/fig10_straight.json";

fs::path toPath(const QString& path) { return fs::path(path.toStdWString()); }
QString fromPath(const fs::path& path) { return QString::fromStdWString(path.wstring()); }

QString curveTypeLabel(CurveType type) {
  switch (type) {
    case CurveType::Straight:
      return MainWindow::tr("straight");
    case CurveType::Ponytail:
      return MainWindow::tr("ponytail");
    case CurveType::Curl:
      return MainWindow::tr("curl");
  }
  return {};
}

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

// --- Tool icons, drawn so the tool bar needs no image files.

QIcon paintedIcon(const std::function<void(QPainter&)>& draw) {
  QPixmap pixmap(48, 48);
  pixmap.fill(Qt::transparent);
  QPainter p(&pixmap);
  p.setRenderHint(QPainter::Antialiasing);
  p.scale(2.0, 2.0);
  draw(p);
  return QIcon(pixmap);
}

QIcon toolIcon(Tool tool, const QPalette& palette) {
  const QColor ink = palette.color(QPalette::WindowText);
  const QColor head = QColor(214, 190, 172);
  auto scalp = [&](QPainter& p) {
    p.setPen(QPen(ink.lighter(250), 1.0));
    p.setBrush(head);
    p.drawEllipse(QRectF(2.5, 3.5, 14, 14));
  };
  switch (tool) {
    case Tool::Navigate:
      return paintedIcon([&](QPainter& p) {
        p.setPen(QPen(ink, 2.0, Qt::SolidLine, Qt::RoundCap));
        p.setBrush(Qt::NoBrush);
        p.drawArc(QRectF(4, 4, 16, 16), 30 * 16, 290 * 16);
        QPainterPath head2;
        head2.moveTo(19.5, 3.5);
        head2.lineTo(19.5, 9.5);
        head2.lineTo(13.5, 8.5);
        p.setBrush(ink);
        p.setPen(Qt::NoPen);
        p.drawPath(head2);
        p.drawEllipse(QPointF(12, 12), 2.2, 2.2);
      });
    case Tool::Straight:
      return paintedIcon([&](QPainter& p) {
        scalp(p);
        QPainterPath path(QPointF(9, 5));
        path.cubicTo(QPointF(16, 4), QPointF(20, 10), QPointF(20, 22));
        p.setPen(QPen(QColor(0, 170, 220), 2.4, Qt::SolidLine, Qt::RoundCap));
        p.setBrush(Qt::NoBrush);
        p.drawPath(path);
        p.setBrush(QColor(0, 170, 220));
        p.drawEllipse(QPointF(9, 5), 1.6, 1.6);
      });
    case Tool::Ponytail:
      return paintedIcon([&](QPainter& p) {
        scalp(p);
        const QColor magenta(220, 30, 170);
        p.setPen(QPen(magenta, 1.8));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(QRectF(10, 3, 8, 5));
        QPainterPath tail(QPointF(16, 6));
        tail.cubicTo(QPointF(22, 9), QPointF(21, 16), QPointF(19, 22));
        p.setPen(QPen(magenta, 2.4, Qt::SolidLine, Qt::RoundCap));
        p.drawPath(tail);
      });
    case Tool::Curl:
      return paintedIcon([&](QPainter& p) {
        scalp(p);
        QPainterPath wave(QPointF(12, 5));
        for (int i = 1; i <= 34; ++i) {
          const double t = i / 34.0;
          wave.lineTo(QPointF(17 + 3.5 * std::sin(t * 3.0 * 2.0 * M_PI) * t, 5 + 17 * t));
        }
        p.setPen(QPen(QColor(215, 160, 0), 2.0, Qt::SolidLine, Qt::RoundCap));
        p.setBrush(Qt::NoBrush);
        p.drawPath(wave);
      });
    case Tool::Probe:
      return paintedIcon([&](QPainter& p) {
        p.setPen(QPen(ink, 1.6));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(QPointF(11, 13), 6, 6);
        p.drawLine(QPointF(11, 4), QPointF(11, 9));
        p.drawLine(QPointF(11, 17), QPointF(11, 22));
        p.drawLine(QPointF(2, 13), QPointF(7, 13));
        p.drawLine(QPointF(15, 13), QPointF(20, 13));
        p.setPen(QPen(QColor(40, 120, 230), 2.2, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(QPointF(11, 13), QPointF(20, 4));
        QPainterPath arrow;
        arrow.moveTo(22, 2);
        arrow.lineTo(16, 4);
        arrow.lineTo(20, 8);
        arrow.closeSubpath();
        p.setBrush(QColor(40, 120, 230));
        p.setPen(Qt::NoPen);
        p.drawPath(arrow);
      });
    case Tool::Pick:
      return paintedIcon([&](QPainter& p) {
        QPainterPath strand(QPointF(4, 2));
        strand.cubicTo(QPointF(4, 10), QPointF(10, 12), QPointF(8, 22));
        p.setPen(QPen(QColor(120, 70, 30), 2.0, Qt::SolidLine, Qt::RoundCap));
        p.setBrush(Qt::NoBrush);
        p.drawPath(strand);
        QPainterPath cursor;
        cursor.moveTo(11, 6);
        cursor.lineTo(11, 21);
        cursor.lineTo(14.5, 17.5);
        cursor.lineTo(17, 22.5);
        cursor.lineTo(19, 21.5);
        cursor.lineTo(16.5, 16.5);
        cursor.lineTo(21, 16.5);
        cursor.closeSubpath();
        p.setPen(QPen(ink, 1.2));
        p.setBrush(palette.color(QPalette::Base));
        p.drawPath(cursor);
      });
    case Tool::Lasso:
      return paintedIcon([&](QPainter& p) {
        p.setPen(QPen(QColor(255, 140, 0), 1.8, Qt::DashLine, Qt::RoundCap));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(QRectF(3, 3, 18, 13));
        QPainterPath tail(QPointF(8, 15));
        tail.cubicTo(QPointF(6, 19), QPointF(10, 20), QPointF(9, 23));
        p.setPen(QPen(QColor(255, 140, 0), 1.8, Qt::SolidLine, Qt::RoundCap));
        p.drawPath(tail);
      });
    case Tool::Cut:
      return paintedIcon([&](QPainter& p) {
        p.setPen(QPen(QColor(120, 70, 30), 1.6, Qt::SolidLine, Qt::RoundCap));
        for (const double x : {7.0, 12.0, 17.0}) p.drawLine(QPointF(x, 2), QPointF(x, 12));
        p.setPen(QPen(QColor(120, 70, 30, 90), 1.6, Qt::DotLine, Qt::RoundCap));
        for (const double x : {7.0, 12.0, 17.0}) p.drawLine(QPointF(x, 15), QPointF(x, 22));
        p.setPen(QPen(QColor(220, 40, 40), 2.4, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(QPointF(2, 13.5), QPointF(22, 13.5));
      });
    case Tool::CurlEdit:
      return paintedIcon([&](QPainter& p) {
        for (const double x0 : {7.0, 15.0}) {
          QPainterPath wave(QPointF(x0, 2));
          for (int i = 1; i <= 30; ++i) {
            const double t = i / 30.0;
            wave.lineTo(QPointF(x0 + 3.0 * std::sin(t * 3.0 * 2.0 * M_PI) * t, 2 + 20 * t));
          }
          p.setPen(QPen(QColor(120, 70, 30), 1.6, Qt::SolidLine, Qt::RoundCap));
          p.setBrush(Qt::NoBrush);
          p.drawPath(wave);
        }
        p.setPen(QPen(QColor(255, 140, 0), 1.4));
        p.drawRect(QRectF(2.5, 1.5, 19, 21));
      });
    case Tool::Drag:
      return paintedIcon([&](QPainter& p) {
        QPainterPath strand(QPointF(6, 2));
        strand.cubicTo(QPointF(6, 10), QPointF(12, 14), QPointF(18, 20));
        p.setPen(QPen(QColor(120, 70, 30), 2.0, Qt::SolidLine, Qt::RoundCap));
        p.setBrush(Qt::NoBrush);
        p.drawPath(strand);
        p.setPen(QPen(QColor(40, 120, 230), 2.0, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(QPointF(9, 11), QPointF(20, 7));
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(40, 120, 230));
        p.drawEllipse(QPointF(9, 11), 2.2, 2.2);
        QPainterPath arrow;
        arrow.moveTo(22, 6);
        arrow.lineTo(17, 4.5);
        arrow.lineTo(18.5, 9.5);
        arrow.closeSubpath();
        p.drawPath(arrow);
      });
    case Tool::Regenerate:
      return paintedIcon([&](QPainter& p) {
        scalp(p);
        p.setPen(QPen(QColor(0, 170, 220), 2.4, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(QPointF(12, 5), QPointF(19, 22));
        p.setPen(QPen(QColor(255, 140, 0), 1.6));
        p.setBrush(Qt::NoBrush);
        p.drawArc(QRectF(1, 12, 10, 10), 30 * 16, 270 * 16);
      });
  }
  return {};
}

QIcon viewIcon(const QString& view, const QPalette& palette) {
  const QColor ink = palette.color(QPalette::WindowText);
  return paintedIcon([&](QPainter& p) {
    // A small cube with the face the camera looks at filled.
    const QPointF f[4] = {{4, 9}, {15, 9}, {15, 20}, {4, 20}};
    const QPointF t[4] = {{4, 9}, {9, 4}, {20, 4}, {15, 9}};
    const QPointF s[4] = {{15, 9}, {20, 4}, {20, 15}, {15, 20}};
    const QColor lit(70, 140, 230);
    const QColor dim = palette.color(QPalette::Base);
    p.setPen(QPen(ink, 1.2));
    p.setBrush(view == "front" || view == "back" ? lit : dim);
    p.drawPolygon(f, 4);
    p.setBrush(view == "top" ? lit : dim);
    p.drawPolygon(t, 4);
    p.setBrush(view == "side" ? lit : dim);
    p.drawPolygon(s, 4);
    if (view == "back") {
      p.setPen(QPen(palette.color(QPalette::Base), 1.6));
      p.drawLine(QPointF(6.5, 11.5), QPointF(12.5, 17.5));
      p.drawLine(QPointF(12.5, 11.5), QPointF(6.5, 17.5));
    }
    if (view == "reset") {
      p.setPen(QPen(lit, 1.8));
      p.setBrush(Qt::NoBrush);
      p.drawRect(QRectF(1.5, 1.5, 21, 21));
    }
  });
}

QString toolHint(Tool tool) {
  switch (tool) {
    case Tool::Navigate:
      return MainWindow::tr(
          "Navigate: drag to rotate, right-drag or wheel to zoom, middle-drag to pan");
    case Tool::Straight:
      return MainWindow::tr(
          "Straight curve: drag from the scalp in the direction the hair should fall");
    case Tool::Ponytail:
      return MainWindow::tr("Ponytail: draw a circle on the scalp, then drag its tail");
    case Tool::Curl:
      return MainWindow::tr("Curl curve: draw a wavy stroke starting on the scalp");
    case Tool::Probe:
      return MainWindow::tr("Probe: click to read the vector field");
    case Tool::Pick:
      return MainWindow::tr(
          "Pick: click a strand to inspect it and select its wisp (Shift adds, Ctrl toggles)");
    case Tool::Lasso:
      return MainWindow::tr(
          "Lasso: drag around wisps to select them (Shift adds, Ctrl removes)");
    case Tool::Cut:
      return MainWindow::tr("Cut: draw a stroke across the selected wisps to shorten them");
    case Tool::CurlEdit:
      return MainWindow::tr("Curl edit: draw a wavy stroke along the selected wisps to curl them");
    case Tool::Drag:
      return MainWindow::tr("Drag: grab a node of a selected master and move it");
    case Tool::Regenerate:
      return MainWindow::tr(
          "Re-generate: drag a straight stroke from the scalp to regrow the selected wisps");
  }
  return {};
}

QString aboutHtml() {
  return MainWindow::
      tr("<h2>HairFlow %1</h2>"
         "<p>Sketch-based, vector-field hairstyling: draw straight, ponytail and curl curves on a "
         "head; HairFlow builds a 3D vector field from them, grows one master strand per wisp "
         "along it and surrounds each master with member strands.</p>"
         "<p>An independent implementation of Wang B, Sun ZX, Zhang Y. <i>Sketch-Based Method for "
         "Interactive Hairstyling</i>. Journal of Software 2009, 20(Suppl.):202–212.</p>"
         "<h3>Licence</h3>"
         "<p>Copyright © the HairFlow authors.</p>"
         "<p>This program is free software: you can redistribute it and/or modify it under the "
         "terms of the GNU General Public License as published by the Free Software Foundation, "
         "either version 3 of the License, or (at your option) any later version "
         "(<b>GPL-3.0-or-later</b>). It is distributed in the hope that it will be useful, but "
         "<b>without any warranty</b>; without even the implied warranty of merchantability or "
         "fitness for a particular purpose. See "
         "<a href=\"https://www.gnu.org/licenses/gpl-3.0.html\">gnu.org/licenses/gpl-3.0</a>.</p>"
         "<p>HairFlow is GPL because it uses CGAL's AABB tree (GPL-3.0-or-later or commercial).</p>"
         "<h3>Heads</h3>"
         "<ul>"
         "<li>The built-in mannequin head is generated by HairFlow's own code.</li>"
         "<li><i>lps_head.obj</i>: \"Infinite, 3D Head Scan\" by Lee Perry-Smith "
         "(Infinite-Realities), CC BY 3.0, based on a work at www.triplegangers.com; conversion by "
         "Morgan McGuire and Guedis Cardenas (Williams College); FBX packaging by Keijiro "
         "Takahashi. Modified (triangulated, welded, scaled to metres, scalp group added).</li>"
         "<li><i>ponytail_head.obj</i>: AMD TressFX 3 ponytail demo head, MIT licence, Copyright "
         "(c) 2016 Advanced Micro Devices, Inc. Modified (head group only, welded, scaled to "
         "metres, scalp group added).</li>"
         "</ul>"
         "<h3>Libraries</h3>"
         "<table cellspacing=\"0\" cellpadding=\"2\">"
         "<tr><td>Qt %2</td><td>LGPL-3.0 (or GPL)</td></tr>"
         "<tr><td>VTK 9</td><td>BSD-3-Clause</td></tr>"
         "<tr><td>CGAL 5.5</td><td>GPL-3.0-or-later / LGPL-3.0-or-later</td></tr>"
         "<tr><td>Eigen 3.4</td><td>MPL-2.0</td></tr>"
         "<tr><td>oneTBB</td><td>Apache-2.0</td></tr>"
         "<tr><td>nlohmann/json</td><td>MIT</td></tr>"
         "<tr><td>CLI11</td><td>BSD-3-Clause</td></tr>"
         "<tr><td>Boost (headers)</td><td>BSL-1.0</td></tr>"
         "</table>")
          .arg(QStringLiteral(HF_VERSION), QString::fromLatin1(qVersion()));
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName("HairFlowMainWindow");
  setWindowIcon(toolIcon(Tool::Straight, palette()));
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks |
                 QMainWindow::AllowNestedDocks);
  undoStack_ = new QUndoStack(this);
  runner_ = new PipelineRunner(this);
  createViewport();
  createDocks();
  createActions();
  createMenus();
  createToolBars();
  createStatusBar();
  connectPanels();

  connect(undoStack_, &QUndoStack::cleanChanged, this, [this](bool) { updateTitle(); });
  connect(runner_, &PipelineRunner::resultReady, this, &MainWindow::onResult);
  connect(runner_, &PipelineRunner::failed, this, &MainWindow::onRunFailed);
  connect(runner_, &PipelineRunner::cancelled, this, [this] {
    statusBar()->showMessage(tr("Generation cancelled; showing the last result"), 4000);
  });
  connect(runner_, &PipelineRunner::busyChanged, this, [this](bool busy) {
    cancelAction_->setEnabled(busy);
    if (busy) {
      progressTimer_->start();
    } else {
      progressTimer_->stop();
      progressBar_->hide();
      cancelButton_->hide();
      viewport_->clearPendingStroke();  // its run failed or was cancelled: no result erases it
    }
  });

  parametersPanel_->setDocument(document_);
  refreshCurvesPanel();
  updateTitle();
  updateActions();
  defaultLayout_ = saveState();
  restoreSettings();
  setTool(Tool::Navigate);
}

MainWindow::~MainWindow() {
  // Commands call back into the window; drop them before the window's members go.
  undoStack_->clear();
}

// --- Construction

void MainWindow::createViewport() {
  viewport_ = new widgets::HairViewport(this);
  viewport_->setObjectName("viewport");
  viewport_->setMinimumSize(320, 240);
  setCentralWidget(viewport_);
}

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
  splitDockWidget(layersDock_, curvesDock_, Qt::Vertical);
  splitDockWidget(parametersDock_, statisticsDock_, Qt::Vertical);
  tabifyDockWidget(statisticsDock_, inspectorDock_);
  tabifyDockWidget(inspectorDock_, editsDock_);
  tabifyDockWidget(editsDock_, wispsDock_);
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

void MainWindow::createActions() {
  const QStyle* s = style();
  newAction_ = new QAction(s->standardIcon(QStyle::SP_FileIcon), tr("&New"), this);
  newAction_->setObjectName("action.new");
  newAction_->setShortcut(QKeySequence::New);
  newAction_->setStatusTip(tr("Start an empty hairstyle on the built-in head"));
  connect(newAction_, &QAction::triggered, this, &MainWindow::newTriggered);

  openAction_ = new QAction(s->standardIcon(QStyle::SP_DialogOpenButton), tr("&Open…"), this);
  openAction_->setObjectName("action.open");
  openAction_->setShortcut(QKeySequence::Open);
  openAction_->setStatusTip(tr("Open a hairstyle document"));
  connect(openAction_, &QAction::triggered, this, &MainWindow::openTriggered);

  saveAction_ = new QAction(s->standardIcon(QStyle::SP_DialogSaveButton), tr("&Save"), this);
  saveAction_->setObjectName("action.save");
  saveAction_->setShortcut(QKeySequence::Save);
  connect(saveAction_, &QAction::triggered, this, [this] { saveTriggered(); });

  saveAsAction_ = new QAction(tr("Save &As…"), this);
  saveAsAction_->setObjectName("action.saveAs");
  saveAsAction_->setShortcut(QKeySequence::SaveAs);
  connect(saveAsAction_, &QAction::triggered, this, [this] { saveAsTriggered(); });

  openHeadAction_ = new QAction(tr("Open &Head…"), this);
  openHeadAction_->setObjectName("action.openHead");
  openHeadAction_->setShortcut(QKeySequence(QStringLiteral("Ctrl+Shift+O")));
  openHeadAction_->setStatusTip(tr("Use a head mesh (OBJ, PLY, OFF, STL)"));
  connect(openHeadAction_, &QAction::triggered, this, &MainWindow::openHeadTriggered);

  exportStrandsAction_ = new QAction(tr("Export &Strands…"), this);
  exportStrandsAction_->setObjectName("action.exportStrands");
  exportStrandsAction_->setShortcut(QKeySequence(QStringLiteral("Ctrl+E")));
  connect(exportStrandsAction_, &QAction::triggered, this, &MainWindow::exportStrandsTriggered);

  exportFieldAction_ = new QAction(tr("Export &Field…"), this);
  exportFieldAction_->setObjectName("action.exportField");
  exportFieldAction_->setShortcut(QKeySequence(QStringLiteral("Ctrl+Shift+E")));
  connect(exportFieldAction_, &QAction::triggered, this, &MainWindow::exportFieldTriggered);

  screenshotAction_ = new QAction(tr("Save Screens&hot…"), this);
  screenshotAction_->setObjectName("action.screenshot");
  screenshotAction_->setShortcut(QKeySequence(Qt::Key_F12));
  connect(screenshotAction_, &QAction::triggered, this, &MainWindow::screenshotTriggered);

  quitAction_ = new QAction(tr("&Quit"), this);
  quitAction_->setObjectName("action.quit");
  quitAction_->setShortcut(QKeySequence::Quit);
  quitAction_->setMenuRole(QAction::QuitRole);
  connect(quitAction_, &QAction::triggered, this, &QWidget::close);

  undoAction_ = undoStack_->createUndoAction(this, tr("&Undo"));
  undoAction_->setObjectName("action.undo");
  undoAction_->setShortcut(QKeySequence::Undo);
  undoAction_->setIcon(s->standardIcon(QStyle::SP_ArrowBack));
  redoAction_ = undoStack_->createRedoAction(this, tr("&Redo"));
  redoAction_->setObjectName("action.redo");
  redoAction_->setShortcuts(
      {QKeySequence(QStringLiteral("Ctrl+Shift+Z")), QKeySequence(QStringLiteral("Ctrl+Y"))});
  redoAction_->setIcon(s->standardIcon(QStyle::SP_ArrowForward));

  deleteCurveAction_ =
      new QAction(s->standardIcon(QStyle::SP_TrashIcon), tr("&Delete Curve"), this);
  deleteCurveAction_->setObjectName("action.deleteCurve");
  deleteCurveAction_->setShortcut(QKeySequence::Delete);
  // Only where a curve is what Delete would mean: the curves list and the viewport.
  deleteCurveAction_->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  curvesDock_->addAction(deleteCurveAction_);
  viewport_->addAction(deleteCurveAction_);
  connect(deleteCurveAction_, &QAction::triggered, this, &MainWindow::deleteCurveTriggered);

  regenerateAction_ =
      new QAction(s->standardIcon(QStyle::SP_BrowserReload), tr("Re&generate"), this);
  regenerateAction_->setObjectName("action.regenerate");
  regenerateAction_->setShortcut(QKeySequence(Qt::Key_F5));
  regenerateAction_->setStatusTip(tr("Run the pipeline again for the current document"));
  connect(regenerateAction_, &QAction::triggered, this,
          [this] { runner_->submit(document_, baseDir_); });

  cancelAction_ =
      new QAction(s->standardIcon(QStyle::SP_BrowserStop), tr("&Cancel Generation"), this);
  cancelAction_->setObjectName("action.cancel");
  cancelAction_->setShortcut(QKeySequence(Qt::Key_Escape));
  cancelAction_->setEnabled(false);
  connect(cancelAction_, &QAction::triggered, this, [this] {
    // Esc first drops a half-drawn sketch, then cancels the generation.
    if (viewport_->sketching()) {
      viewport_->cancelSketch();
    } else {
      runner_->cancel();
    }
  });

  aboutAction_ = new QAction(tr("&About HairFlow"), this);
  aboutAction_->setObjectName("action.about");
  aboutAction_->setMenuRole(QAction::AboutRole);
  connect(aboutAction_, &QAction::triggered, this, &MainWindow::aboutTriggered);

  toolGroup_ = new QActionGroup(this);
  toolGroup_->setExclusive(true);
  struct ToolInfo {
    Tool tool;
    QString text;
    Qt::Key key;
    const char* name;
  };
  // The sketch tools, then the wisp edit tools of §2.2 (a separator between the groups).
  const ToolInfo tools[] = {
      {Tool::Navigate, tr("Navigate"), Qt::Key_N, "navigate"},
      {Tool::Straight, tr("Straight"), Qt::Key_S, "straight"},
      {Tool::Ponytail, tr("Ponytail"), Qt::Key_T, "ponytail"},
      {Tool::Curl, tr("Curl"), Qt::Key_C, "curl"},
      {Tool::Probe, tr("Probe"), Qt::Key_P, "probe"},
      {Tool::Pick, tr("Pick Strand"), Qt::Key_I, "pick strand"},
      {Tool::Lasso, tr("Lasso Select"), Qt::Key_L, "lasso"},
      {Tool::Cut, tr("Cut"), Qt::Key_X, "cut"},
      {Tool::CurlEdit, tr("Curl Edit"), Qt::Key_U, "curl edit"},
      {Tool::Drag, tr("Drag"), Qt::Key_D, "drag"},
      {Tool::Regenerate, tr("Re-generate"), Qt::Key_G, "regenerate"},
  };
  for (const auto& info : tools) {
    auto* action = new QAction(toolIcon(info.tool, palette()), info.text, toolGroup_);
    action->setCheckable(true);
    action->setShortcut(QKeySequence(info.key));
    action->setData(static_cast<int>(info.tool));
    action->setObjectName(QStringLiteral("tool.") + QString::fromLatin1(info.name));
    action->setToolTip(QStringLiteral("%1 (%2)<br><small>%3</small>")
                           .arg(info.text,
                                QKeySequence(info.key).toString(QKeySequence::NativeText),
                                toolHint(info.tool)));
    action->setStatusTip(toolHint(info.tool));
    const Tool tool = info.tool;
    connect(action, &QAction::triggered, this, [this, tool] { setTool(tool); });
  }

  struct ViewInfo {
    QString name;
    QString text;
    QKeySequence key;
  };
  const ViewInfo views[] = {
      {"front", tr("Front"), QKeySequence(Qt::Key_1)},
      {"side", tr("Side"), QKeySequence(Qt::Key_3)},
      {"back", tr("Back"), QKeySequence(QStringLiteral("Ctrl+1"))},
      {"top", tr("Top"), QKeySequence(Qt::Key_7)},
  };
  for (const auto& info : views) {
    auto* action = new QAction(viewIcon(info.name, palette()), info.text, this);
    action->setObjectName(QStringLiteral("view.") + info.name);
    action->setShortcut(info.key);
    action->setToolTip(
        QStringLiteral("%1 view (%2)").arg(info.text, info.key.toString(QKeySequence::NativeText)));
    const QString name = info.name;
    connect(action, &QAction::triggered, this, [this, name] { viewport_->setView(name); });
    viewActions_.push_back(action);
  }
  auto* reset = new QAction(viewIcon("reset", palette()), tr("Reset Camera"), this);
  reset->setObjectName("view.reset");
  reset->setShortcut(QKeySequence(Qt::Key_Home));
  reset->setToolTip(tr("Frame everything from the current direction (Home)"));
  connect(reset, &QAction::triggered, this, [this] { viewport_->resetCamera(); });
  viewActions_.push_back(reset);
}

void MainWindow::addToolActions(QWidget* container) const {
  for (QAction* action : toolGroup_->actions()) {
    if (action->data().toInt() == static_cast<int>(Tool::Lasso)) {
      auto* separator = new QAction(container);
      separator->setSeparator(true);
      container->addAction(separator);
    }
    container->addAction(action);
  }
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(newAction_);
  file->addAction(openAction_);
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  file->addAction(saveAction_);
  file->addAction(saveAsAction_);
  file->addSeparator();
  file->addAction(openHeadAction_);
  file->addSeparator();
  file->addAction(exportStrandsAction_);
  file->addAction(exportFieldAction_);
  file->addAction(screenshotAction_);
  file->addSeparator();
  file->addAction(quitAction_);
  updateRecentMenu();

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addAction(undoAction_);
  edit->addAction(redoAction_);
  edit->addSeparator();
  edit->addAction(deleteCurveAction_);
  edit->addSeparator();
  edit->addAction(regenerateAction_);
  edit->addAction(cancelAction_);

  QMenu* tools = menuBar()->addMenu(tr("&Tools"));
  addToolActions(tools);

  viewMenu_ = menuBar()->addMenu(tr("&View"));
  for (QAction* action : viewActions_) {
    if (action == viewActions_.back()) viewMenu_->addSeparator();
    viewMenu_->addAction(action);
  }
  viewMenu_->addSeparator();
  QMenu* panels = viewMenu_->addMenu(tr("&Panels"));
  for (QDockWidget* dock :
       {layersDock_, curvesDock_, parametersDock_, inspectorDock_, statisticsDock_, editsDock_,
        wispsDock_}) {
    panels->addAction(dock->toggleViewAction());
  }
  panels->addSeparator();
  QAction* resetLayout = panels->addAction(tr("&Reset Layout"));
  resetLayout->setObjectName("action.resetLayout");
  connect(resetLayout, &QAction::triggered, this, [this] {
    restoreState(defaultLayout_);
    applyDefaultDockSizes();
  });

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(aboutAction_);
  help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::createToolBars() {
  QToolBar* file = addToolBar(tr("File"));
  file->setObjectName("fileToolBar");
  file->addAction(newAction_);
  file->addAction(openAction_);
  file->addAction(saveAction_);
  file->addSeparator();
  file->addAction(undoAction_);
  file->addAction(redoAction_);

  QToolBar* tools = addToolBar(tr("Tools"));
  tools->setObjectName("toolsToolBar");
  tools->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  addToolActions(tools);

  QToolBar* views = addToolBar(tr("Views"));
  views->setObjectName("viewsToolBar");
  views->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  views->addActions(viewActions_);

  QMenu* toolbars = viewMenu_->addMenu(tr("&Tool Bars"));
  for (QToolBar* bar : {file, tools, views}) {
    bar->setIconSize(QSize(22, 22));
    toolbars->addAction(bar->toggleViewAction());
  }
}

void MainWindow::createStatusBar() {
  errorLabel_ = new QLabel;
  errorLabel_->setObjectName("errorLabel");
  errorLabel_->setStyleSheet("QLabel { color: #b00020; font-weight: 600; padding: 0 6px; }");
  errorLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  errorLabel_->hide();
  summaryLabel_ = new QLabel;
  summaryLabel_->setObjectName("summaryLabel");
  summaryLabel_->setContentsMargins(8, 0, 8, 0);
  progressBar_ = new QProgressBar;
  progressBar_->setObjectName("progressBar");
  progressBar_->setRange(0, 100);
  progressBar_->setMaximumWidth(180);
  progressBar_->setMaximumHeight(16);
  progressBar_->setFormat(tr("Generating… %p%"));
  progressBar_->hide();
  cancelButton_ = new QToolButton;
  cancelButton_->setObjectName("cancelButton");
  cancelButton_->setDefaultAction(cancelAction_);
  cancelButton_->setToolButtonStyle(Qt::ToolButtonIconOnly);
  cancelButton_->setAutoRaise(true);
  cancelButton_->hide();
  statusBar()->addWidget(errorLabel_, 1);
  statusBar()->addPermanentWidget(progressBar_);
  statusBar()->addPermanentWidget(cancelButton_);
  statusBar()->addPermanentWidget(summaryLabel_);
  progressTimer_ = new QTimer(this);
  progressTimer_->setInterval(100);
  connect(progressTimer_, &QTimer::timeout, this, &MainWindow::onProgressTick);
}

void MainWindow::connectPanels() {
  using widgets::FieldLayer;
  using widgets::Layer;
  // Viewport intents and reports.
  connect(viewport_, &widgets::HairViewport::strokeDrawn, this, &MainWindow::onStrokeDrawn);
  viewport_->setStrokeCheck([this](CurveType type, bool circle, const Stroke& stroke) {
    return strokeRefusal(type, circle, stroke);
  });
  connect(viewport_, &widgets::HairViewport::strokeRefused, this, &MainWindow::showError);
  connect(viewport_, &widgets::HairViewport::probed, this, [this](const FieldProbe& probe) {
    inspectorPanel_->showProbe(probe, probe.curve >= 0 ? curveName(probe.curve) : QString());
    inspectorDock_->show();
    inspectorDock_->raise();
    statusBar()->showMessage(probe.insideGrid ? tr("|v| = %1 at (%2, %3, %4)")
                                                    .arg(probe.magnitude, 0, 'f', 4)
                                                    .arg(probe.position.x(), 0, 'f', 3)
                                                    .arg(probe.position.y(), 0, 'f', 3)
                                                    .arg(probe.position.z(), 0, 'f', 3)
                                              : tr("Outside the field grid"),
                             5000);
  });
  connect(viewport_, &widgets::HairViewport::strandPicked, this,
          [this](const widgets::StrandReport& report) {
            inspectorPanel_->showStrand(report);
            inspectorDock_->show();
            inspectorDock_->raise();
          });
  connect(viewport_, &widgets::HairViewport::statusMessage, this,
          [this](const QString& message) { statusBar()->showMessage(message, 5000); });
  connect(viewport_, &widgets::HairViewport::frameRendered, statisticsPanel_,
          &widgets::StatisticsPanel::setFrameTime);

  // Layers: view state only, never the document.
  for (int i = 0; i < widgets::kLayerCount; ++i) {
    const auto layer = static_cast<Layer>(i);
    layersPanel_->setLayerChecked(layer, viewport_->scene().layerVisible(layer));
  }
  for (int i = 0; i < widgets::kFieldLayerCount; ++i) {
    const auto layer = static_cast<FieldLayer>(i);
    layersPanel_->setFieldLayerChecked(layer, viewport_->fieldLayers().layerVisible(layer));
  }
  // The panel's style controls start from their own defaults; make the field layers match.
  viewport_->fieldLayers().setGlyphMode(layersPanel_->glyphMode());
  viewport_->fieldLayers().setStride(layersPanel_->stride());
  viewport_->fieldLayers().setSlice(layersPanel_->sliceAxis(), layersPanel_->slicePosition());
  viewport_->fieldLayers().setSeedMode(layersPanel_->seedMode());
  viewport_->setStrandColoring(layersPanel_->strandColoring());
  connect(layersPanel_, &widgets::LayersPanel::layerToggled, this, [this](Layer layer, bool on) {
    viewport_->scene().setLayerVisible(layer, on);
    viewport_->renderNow();
  });
  connect(layersPanel_, &widgets::LayersPanel::headOpacityChanged, this, [this](double opacity) {
    viewport_->scene().setHeadOpacity(opacity);
    viewport_->renderNow();
  });
  connect(layersPanel_, &widgets::LayersPanel::fieldLayerToggled, this,
          [this](FieldLayer layer, bool on) {
            viewport_->fieldLayers().setLayerVisible(layer, on);
            viewport_->renderNow();
          });
  connect(layersPanel_, &widgets::LayersPanel::strandColoringChanged, this,
          [this](widgets::StrandColoring coloring) { viewport_->setStrandColoring(coloring); });
  connect(layersPanel_, &widgets::LayersPanel::glyphModeChanged, this,
          [this](widgets::GlyphMode mode) {
            viewport_->fieldLayers().setGlyphMode(mode);
            viewport_->renderNow();
          });
  connect(layersPanel_, &widgets::LayersPanel::sliceChanged, this,
          [this](int axis, double fraction) {
            viewport_->fieldLayers().setSlice(axis, fraction);
            viewport_->renderNow();
          });
  connect(layersPanel_, &widgets::LayersPanel::strideChanged, this, [this](int stride) {
    viewport_->fieldLayers().setStride(stride);
    viewport_->renderNow();
  });
  connect(layersPanel_, &widgets::LayersPanel::seedModeChanged, this,
          [this](widgets::SeedMode mode) {
            viewport_->fieldLayers().setSeedMode(mode);
            viewport_->renderNow();
          });

  // Curves: selection and hiding are view state; deletion is a command.
  connect(curvesPanel_, &widgets::CurvesPanel::currentCurveChanged, this, [this](int index) {
    const bool generated = lastResult_ && lastResult_->curves && index >= 0 &&
                           index < static_cast<int>(lastResult_->curves->size());
    viewport_->highlightCurve(generated ? index : -1);
    updateActions();
  });
  connect(curvesPanel_, &widgets::CurvesPanel::curveHiddenChanged, this,
          [this](int index, bool hidden) { viewport_->setCurveHidden(index, hidden); });
  connect(curvesPanel_, &widgets::CurvesPanel::deleteRequested, this, [this](int index) {
    if (index < 0 || index >= static_cast<int>(document_.curves.size())) return;
    pushDocument(withCurveRemoved(document_, static_cast<std::size_t>(index)),
                 tr("Delete curve %1").arg(curveName(index)));
  });

  // Parameters: every edit is a (merging) command.
  connect(
      parametersPanel_, &widgets::ParametersPanel::documentEdited, this,
      [this](HairstyleDocument edited) {
        if (edited == document_) return;
        // New regions: edits by index alone (older documents) first get their wisps' roots.
        if (edited.wisps.count != document_.wisps.count && lastResult_ && lastResult_->masters &&
            resultDocument_ == document_) {
          edited.edits = withRoots(edited.edits, *lastResult_->masters);
        }
        undoStack_->push(makeParameterCommand({document_, baseDir_}, {edited, baseDir_},
                                              [this](const DocumentState& s) { applyState(s); }));
      });
  connect(parametersPanel_, &widgets::ParametersPanel::openHeadRequested, this,
          &MainWindow::openHeadTriggered);

  // Wisp edits (§2.2): the selection is view state; the edit list is changed by commands.
  connect(viewport_, &widgets::HairViewport::selectionChanged, this,
          [this](const std::vector<std::int32_t>& wisps) {
            editsPanel_->setSelection(wisps);
            wispsPanel_->setSelection(wisps);
          });
  connect(wispsPanel_, &widgets::WispsPanel::selectionRequested, this,
          [this](const std::vector<std::int32_t>& wisps) {
            try {
              viewport_->setSelection(wisps);
            } catch (const std::exception& e) {
              showError(tr("Select wisps: %1").arg(QString::fromUtf8(e.what())));
            }
          });
  connect(wispsPanel_, &widgets::WispsPanel::wispActivated, this, [this](std::int32_t wisp) {
    if (auto framed = viewport_->scene().frameWisp(wisp); !framed) {
      showError(QString::fromStdString(framed.error().message));
      return;
    }
    viewport_->renderNow();
  });
  connect(viewport_, &widgets::HairViewport::editStrokeDrawn, this,
          &MainWindow::onEditStrokeDrawn);
  connect(viewport_, &widgets::HairViewport::regenerateStrokeDrawn, this,
          &MainWindow::onRegenerateStrokeDrawn);
  connect(viewport_, &widgets::HairViewport::dragFinished, this, &MainWindow::onDragFinished);
  connect(editsPanel_, &widgets::EditsPanel::selectionClearRequested, this, [this] {
    try {
      viewport_->setSelection({});
    } catch (const std::exception& e) {
      showError(tr("Clear selection: %1").arg(QString::fromUtf8(e.what())));
    }
  });
  connect(editsPanel_, &widgets::EditsPanel::editSelected, this, [this](int index) {
    try {
      if (index < 0 || index >= static_cast<int>(document_.edits.size())) return;
      viewport_->setSelection(document_.edits[static_cast<std::size_t>(index)].wisps);
    } catch (const std::exception& e) {
      showError(tr("Select edit: %1").arg(QString::fromUtf8(e.what())));
    }
  });
  connect(editsPanel_, &widgets::EditsPanel::editEnabledToggled, this,
          [this](int index, bool enabled) {
            if (index < 0 || index >= static_cast<int>(document_.edits.size())) return;
            const auto i = static_cast<std::size_t>(index);
            if (document_.edits[i].enabled == enabled) return;
            pushDocument(withEditEnabled(document_, i, enabled),
                         (enabled ? tr("Enable edit %1") : tr("Disable edit %1")).arg(index));
          });
  connect(editsPanel_, &widgets::EditsPanel::editRemoveRequested, this, [this](int index) {
    if (index < 0 || index >= static_cast<int>(document_.edits.size())) return;
    pushDocument(withEditRemoved(document_, static_cast<std::size_t>(index)),
                 tr("Remove edit %1").arg(index));
  });
  connect(editsPanel_, &widgets::EditsPanel::editMoveRequested, this,
          [this](int index, int newIndex) {
            const int count = static_cast<int>(document_.edits.size());
            if (index < 0 || index >= count || newIndex < 0 || newIndex >= count ||
                index == newIndex)
              return;
            pushDocument(withEditMoved(document_, static_cast<std::size_t>(index),
                                       static_cast<std::size_t>(newIndex)),
                         tr("Move edit %1").arg(index));
          });
}

// --- Documents

void MainWindow::applyState(const DocumentState& state) {
  // The command executor: nothing thrown here may reach the event loop.
  try {
    document_ = rebased(state, baseDir_).document;
    parametersPanel_->setDocument(document_);
    refreshCurvesPanel();
    refreshEditsPanel();
    runner_->submit(document_, baseDir_);
    updateTitle();
    updateActions();
  } catch (const std::exception& e) {
    showError(tr("Could not apply the change: %1").arg(QString::fromUtf8(e.what())));
  }
}

void MainWindow::pushDocument(const HairstyleDocument& after, const QString& text) {
  undoStack_->push(new DocumentCommand({document_, baseDir_}, {after, baseDir_}, text,
                                       [this](const DocumentState& s) { applyState(s); }));
}

void MainWindow::replaceDocument(const HairstyleDocument& document, const fs::path& baseDir,
                                 const QString& path) {
  undoStack_->clear();
  documentPath_ = toPath(path);
  baseDir_ = baseDir;
  frameNextResult_ = true;
  curvesPanel_->setCurves({}, {});
  inspectorPanel_->clear();
  applyState({document, baseDir});
  undoStack_->setClean();
}

bool MainWindow::openPath(const QString& path) {
  if (isDocumentFile(path)) return openDocument(path);
  // A head mesh on a new document: read and checked before the current document is replaced.
  const auto next = withLoadedHead(HairstyleDocument{}, path, {});
  if (!next) return false;
  newDocument();
  pushDocument(*next, tr("Set head %1").arg(QFileInfo(path).fileName()));
  frameNextResult_ = true;
  return true;
}

bool MainWindow::openDocument(const QString& path) {
  try {
    const auto read = readDocument(toPath(path));
    if (!read) {
      showFileError(tr("Open"), tr("Could not open %1:\n%2")
                                    .arg(QDir::toNativeSeparators(path),
                                         QString::fromStdString(read.error().message)));
      return false;
    }
    const QFileInfo info(path);
    replaceDocument(*read, toPath(info.absolutePath()), info.absoluteFilePath());
    addRecentFile(info.absoluteFilePath());
    statusBar()->showMessage(tr("Opened %1").arg(info.fileName()), 4000);
    return true;
  } catch (const std::exception& e) {
    showFileError(tr("Open"), tr("Could not open %1: %2").arg(path, QString::fromUtf8(e.what())));
    return false;
  }
}

void MainWindow::openExample() {
  const QString example = findExample();
  if (!example.isEmpty()) {
    const auto read = readDocument(toPath(example));
    if (read) {
      replaceDocument(*read, toPath(QFileInfo(example).absolutePath()), QString());
      statusBar()->showMessage(
          tr("Example hairstyle: straight hair (Fig. 10). Sketch curves to change it."), 8000);
      return;
    }
    showError(tr("Example %1: %2").arg(example, QString::fromStdString(read.error().message)));
  }
  newDocument();
}

void MainWindow::newDocument() { replaceDocument(HairstyleDocument{}, {}, QString()); }

bool MainWindow::saveDocumentAs(const QString& path) {
  try {
    const QFileInfo info(path);
    const fs::path folder = toPath(info.absolutePath());
    const DocumentState saved = rebased({document_, baseDir_}, folder);
    if (auto ok = writeDocument(saved.document, toPath(info.absoluteFilePath())); !ok) {
      showFileError(tr("Save"), tr("Could not save %1:\n%2")
                                    .arg(QDir::toNativeSeparators(path),
                                         QString::fromStdString(ok.error().message)));
      return false;
    }
    // The same files, now named from the document's folder; the result on screen is unchanged.
    document_ = saved.document;
    baseDir_ = folder;
    documentPath_ = toPath(info.absoluteFilePath());
    parametersPanel_->setDocument(document_);
    undoStack_->setClean();
    addRecentFile(info.absoluteFilePath());
    updateTitle();
    statusBar()->showMessage(tr("Saved %1").arg(info.fileName()), 4000);
    return true;
  } catch (const std::exception& e) {
    showFileError(tr("Save"), tr("Could not save %1: %2").arg(path, QString::fromUtf8(e.what())));
    return false;
  }
}

std::optional<HairstyleDocument> MainWindow::withLoadedHead(const HairstyleDocument& document,
                                                            const QString& meshFile,
                                                            const fs::path& folder) {
  try {
    const QString absolute = QFileInfo(meshFile).absoluteFilePath();
    HairstyleDocument next = withHead(document, toPath(absolute), folder);
    // Read and checked first (core's head loading: the mesh, its scalp): a head that fails to
    // load never becomes the document's.
    if (const auto head = loadHead(next.head, folder); !head) {
      showError(tr("Open head: %1").arg(QString::fromStdString(head.error().message)));
      return std::nullopt;
    }
    return next;
  } catch (const std::exception& e) {
    showError(tr("Open head: %1").arg(QString::fromUtf8(e.what())));
    return std::nullopt;
  }
}

bool MainWindow::setHeadMesh(const QString& meshFile) {
  try {
    const fs::path folder = documentPath_.empty() ? fs::path() : baseDir_;
    const auto next = withLoadedHead(document_, meshFile, folder);
    if (!next) return false;
    pushDocument(*next, tr("Set head %1").arg(QFileInfo(meshFile).fileName()));
    frameNextResult_ = true;
    return true;
  } catch (const std::exception& e) {
    showError(tr("Open head: %1").arg(QString::fromUtf8(e.what())));
    return false;
  }
}

bool MainWindow::exportStrands(const QString& path) {
  if (!lastResult_) {
    showError(tr("Nothing to export yet: no hairstyle has been generated"));
    return false;
  }
  try {
    QGuiApplication::setOverrideCursor(Qt::WaitCursor);
    const auto ok = writeStrands(lastResult_->allStrands(), toPath(path));
    QGuiApplication::restoreOverrideCursor();
    if (!ok) {
      showFileError(tr("Export strands"), QString::fromStdString(ok.error().message));
      return false;
    }
    statusBar()->showMessage(tr("Exported strands to %1").arg(QFileInfo(path).fileName()), 4000);
    return true;
  } catch (const std::exception& e) {
    QGuiApplication::restoreOverrideCursor();
    showFileError(tr("Export strands"), QString::fromUtf8(e.what()));
    return false;
  }
}

bool MainWindow::exportField(const QString& path) {
  if (!lastResult_ || !lastResult_->field) {
    showError(tr("Nothing to export yet: no field has been computed"));
    return false;
  }
  try {
    const auto ok = writeField(*lastResult_->field, toPath(path));
    if (!ok) {
      showFileError(tr("Export field"), QString::fromStdString(ok.error().message));
      return false;
    }
    statusBar()->showMessage(tr("Exported the field to %1").arg(QFileInfo(path).fileName()), 4000);
    return true;
  } catch (const std::exception& e) {
    showFileError(tr("Export field"), QString::fromUtf8(e.what()));
    return false;
  }
}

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

QString MainWindow::documentPath() const { return fromPath(documentPath_); }

// --- Pipeline and viewport

QString MainWindow::strokeRefusal(CurveType type, bool circle, const Stroke& stroke) const {
  try {
    Expected<void> ok;
    if (lastResult_ && lastResult_->head && resultDocument_.head == document_.head) {
      ok = circle ? checkCircleStroke(stroke, *lastResult_->head)
                  : checkStroke(stroke, type, *lastResult_->head, document_.grid);
    } else if (strokePixelLength(stroke) < kMinStrokePixels) {
      // No head to check against yet (its first run is pending): at least refuse a click.
      const QString name = circle ? tr("ponytail circle")
                                  : tr("%1 stroke").arg(QString::fromUtf8(curveTypeName(type)));
      return tr("Stroke not added: %1: %2 px long, draw at least %3 px")
          .arg(name)
          .arg(std::round(strokePixelLength(stroke) * 10.0) / 10.0)
          .arg(kMinStrokePixels);
    }
    if (ok) return {};
    return tr("Stroke not added: %1").arg(QString::fromStdString(ok.error().message));
  } catch (const std::exception& e) {
    return tr("Stroke not added: %1").arg(QString::fromUtf8(e.what()));
  }
}

void MainWindow::onStrokeDrawn(CurveType type, const Stroke& stroke,
                               const std::optional<Stroke>& circle) {
  // The viewport checked both strokes when they ended; a stroke from elsewhere is checked here.
  for (const auto& [part, isCircle] : {std::pair{&stroke, false}, std::pair{circle ? &*circle : nullptr, true}}) {
    if (part == nullptr) continue;
    if (const QString refusal = strokeRefusal(type, isCircle, *part); !refusal.isEmpty()) {
      showError(refusal);
      return;
    }
  }
  HairCurve curve;
  curve.type = type;
  curve.stroke = stroke;
  if (type == CurveType::Ponytail) curve.circleStroke = circle;
  const std::size_t index = document_.curves.size();
  // Refuse a stroke core cannot turn into a curve (it misses the scalp, a curl with no waves)
  // here, with core's reason, instead of adding a curve that breaks every later run.
  if (lastResult_ && lastResult_->head && resultDocument_.head == document_.head) {
    try {
      const auto geometry = buildCurveGeometry(curve, index, *lastResult_->head, document_.field);
      if (!geometry) {
        showError(tr("Stroke not added: %1").arg(QString::fromStdString(geometry.error().message)));
        return;
      }
    } catch (const std::exception& e) {
      showError(tr("Stroke not added: %1").arg(QString::fromUtf8(e.what())));
      return;
    }
  }
  clearError();
  pushDocument(withCurveAdded(document_, std::move(curve)),
               tr("Add %1 curve").arg(curveTypeLabel(type)));
}

// --- Wisp edits (§2.2)

namespace {

QString editLabel(EditType type) {
  switch (type) {
    case EditType::Cut:
      return MainWindow::tr("cut");
    case EditType::Curl:
      return MainWindow::tr("curl");
    case EditType::Drag:
      return MainWindow::tr("drag");
    case EditType::Regenerate:
      return MainWindow::tr("re-generate");
  }
  return {};
}

}  // namespace

void MainWindow::onEditStrokeDrawn(EditType type, const Stroke& stroke) {
  try {
    WispEdit edit;
    edit.type = type;
    edit.wisps = viewport_->selection();
    edit.stroke = stroke;
    pushEdit(std::move(edit), tr("Add %1 edit").arg(editLabel(type)));
  } catch (const std::exception& e) {
    showError(tr("Edit not added: %1").arg(QString::fromUtf8(e.what())));
  }
}

void MainWindow::onRegenerateStrokeDrawn(const Stroke& stroke) {
  try {
    HairCurve curve;
    curve.type = CurveType::Straight;
    curve.stroke = stroke;
    if (const QString refusal = strokeRefusal(CurveType::Straight, false, stroke); !refusal.isEmpty()) {
      showError(tr("Re-generate not added: %1").arg(refusal));
      return;
    }
    // As for a sketched curve: a stroke core cannot turn into a curve is refused with its reason.
    if (lastResult_ && lastResult_->head && resultDocument_.head == document_.head) {
      const auto geometry =
          buildCurveGeometry(curve, document_.curves.size(), *lastResult_->head, document_.field);
      if (!geometry) {
        showError(tr("Re-generate not added: %1")
                      .arg(QString::fromStdString(geometry.error().message)));
        return;
      }
    }
    WispEdit edit;
    edit.type = EditType::Regenerate;
    edit.wisps = viewport_->selection();
    edit.curves.push_back(std::move(curve));
    pushEdit(std::move(edit), tr("Add %1 edit").arg(editLabel(EditType::Regenerate)));
  } catch (const std::exception& e) {
    showError(tr("Re-generate not added: %1").arg(QString::fromUtf8(e.what())));
  }
}

void MainWindow::onDragFinished(std::int32_t wisp, std::int32_t node,
                                const Eigen::Vector3d& translation) {
  try {
    WispEdit edit;
    if (lastResult_ && lastResult_->masters) {
      // The edit the viewport previewed while dragging (the same core call on the same masters).
      edit = makeDragEdit(*lastResult_->masters, viewport_->selection(), wisp, static_cast<std::size_t>(std::max(0, node)),
                          translation);
    } else {
      edit.type = EditType::Drag;
      edit.wisps = viewport_->selection();
      if (std::find(edit.wisps.begin(), edit.wisps.end(), wisp) == edit.wisps.end()) {
        edit.wisps.insert(std::lower_bound(edit.wisps.begin(), edit.wisps.end(), wisp), wisp);
      }
      edit.node = node;
      edit.translation = translation;
    }
    pushEdit(std::move(edit), tr("Add %1 edit").arg(editLabel(EditType::Drag)));
  } catch (const std::exception& e) {
    showError(tr("Drag not added: %1").arg(QString::fromUtf8(e.what())));
  }
}

void MainWindow::pushEdit(WispEdit edit, const QString& text) {
  if (edit.wisps.empty()) {
    showError(tr("Select wisps first (Pick or Lasso), then draw the %1 edit")
                  .arg(editLabel(edit.type)));
    return;
  }
  clearError();
  // Where the chosen hair is, so the edit keeps it when the regions change (issue 9): the roots of
  // the selected wisps in the hairstyle the selection was made on.
  if (edit.roots.empty() && lastResult_ && lastResult_->masters) {
    auto roots = wispRoots(*lastResult_->masters, edit.wisps);
    if (roots.size() == edit.wisps.size()) edit.roots = std::move(roots);
  }
  HairstyleDocument after = withEditAdded(document_, std::move(edit));
  auto* command = new DocumentCommand({document_, baseDir_}, {after, baseDir_}, text,
                                      [this](const DocumentState& s) { applyState(s); });
  pendingEdit_ = std::move(after);
  pendingCommand_ = command;
  undoStack_->push(command);
}

void MainWindow::checkPendingEdit(const HairstyleDocument& document) {
  if (!pendingEdit_) return;
  if (document != *pendingEdit_) {
    // The document moved on (another change, an undo) before the edit's run reported.
    if (document_ != *pendingEdit_) pendingEdit_.reset();
    return;
  }
  const HairstyleDocument edited = *std::exchange(pendingEdit_, std::nullopt);
  if (!lastResult_ || !lastResult_->editReports || edited.edits.empty()) return;
  const std::size_t index = edited.edits.size() - 1;
  if (index >= lastResult_->editReports->size()) return;
  const EditReport& report = (*lastResult_->editReports)[index];
  if (report.applied) return;
  // The newest command is this edit's: undo it and drop it, so the hairstyle is as it was.
  // Later, from the event loop: a document submitted while the runner reports would wait for
  // a run that never starts. `command` is only dereferenced once the stack shows it is still
  // the newest command.
  DocumentCommand* command = std::exchange(pendingCommand_, nullptr);
  const QString message = QString::fromStdString(report.message);
  QTimer::singleShot(0, this, [this, command, edited, message] {
    try {
      const int top = undoStack_->index() - 1;
      if (top < 0 || undoStack_->command(top) != command || document_ != edited) return;
      command->discardOnUndo();
      undoStack_->undo();
      statusBar()->showMessage(tr("Edit not applied, undone: %1").arg(message), 10000);
    } catch (const std::exception& e) {
      showError(tr("Could not undo the edit: %1").arg(QString::fromUtf8(e.what())));
    }
  });
}

void MainWindow::refreshEditsPanel() {
  const bool current = lastResult_ && lastResult_->editReports && resultDocument_ == document_;
  editsPanel_->setEdits(document_.edits,
                        current ? *lastResult_->editReports : std::vector<EditReport>{});
}

void MainWindow::onResult(std::shared_ptr<const PipelineResult> result,
                          const HairstyleDocument& document, double wallSeconds) {
  try {
    lastResult_ = std::move(result);
    resultDocument_ = document;
    lastFidelity_ = curveFidelityOf(*lastResult_);
    viewport_->showResult(lastResult_, document);
    if (frameNextResult_) {
      viewport_->setView("front");
      frameNextResult_ = false;
    }
    refreshCurvesPanel();
    refreshEditsPanel();
    wispsPanel_->setWisps(*lastResult_);
    wispsPanel_->setSelection(viewport_->selection());
    const int curves = lastResult_->curves ? static_cast<int>(lastResult_->curves->size()) : 0;
    for (int i = 0; i < curves; ++i) {
      if (curvesPanel_->curveHidden(i)) viewport_->setCurveHidden(i, true);
    }
    const int selected = curvesPanel_->currentCurve();
    viewport_->highlightCurve(selected < curves ? selected : -1);
    statisticsPanel_->setResult(*lastResult_, wallSeconds);
    const std::size_t strands = (lastResult_->masters ? lastResult_->masters->strandCount() : 0) +
                                (lastResult_->members ? lastResult_->members->strandCount() : 0);
    const std::size_t nodes = (lastResult_->masters ? lastResult_->masters->pointCount() : 0) +
                              (lastResult_->members ? lastResult_->members->pointCount() : 0);
    summaryLabel_->setText(tr("%1 strands · %2 nodes · %3 ms")
                               .arg(QLocale().toString(static_cast<qulonglong>(strands)),
                                    QLocale().toString(static_cast<qulonglong>(nodes)))
                               .arg(1000.0 * wallSeconds, 0, 'f', 0));
    if (document == document_) clearError();
    updateActions();
    checkPendingEdit(document);
  } catch (const std::exception& e) {
    showError(tr("Could not show the result: %1").arg(QString::fromUtf8(e.what())));
  }
}

void MainWindow::onRunFailed(const QString& message) {
  showError(lastResult_ ? tr("%1 — showing the last good result").arg(message) : message);
}

void MainWindow::onProgressTick() {
  if (!runner_->busy() || runner_->elapsedMilliseconds() < kProgressDelayMs) return;
  progressBar_->setValue(static_cast<int>(std::lround(100.0 * runner_->progress())));
  progressBar_->show();
  cancelButton_->show();
}

void MainWindow::refreshCurvesPanel() {
  std::vector<const CurveGeometry*> fitted(document_.curves.size(), nullptr);
  if (lastResult_ && lastResult_->curves) {
    const auto& geometry = *lastResult_->curves;
    for (std::size_t i = 0;
         i < fitted.size() && i < geometry.size() && i < resultDocument_.curves.size(); ++i) {
      if (resultDocument_.curves[i] == document_.curves[i]) fitted[i] = &geometry[i];
    }
  }
  curvesPanel_->setCurves(document_.curves, fitted, lastFidelity_);
}

void MainWindow::setTool(Tool tool) {
  viewport_->setTool(tool);
  for (QAction* action : toolGroup_->actions()) {
    if (action->data().toInt() == static_cast<int>(tool)) action->setChecked(true);
  }
  statusBar()->showMessage(toolHint(tool), 6000);
  if (tool == Tool::Lasso || tool == Tool::Cut || tool == Tool::CurlEdit || tool == Tool::Drag ||
      tool == Tool::Regenerate) {
    editsDock_->show();
    editsDock_->raise();
  }
}

// --- Menu actions

void MainWindow::newTriggered() {
  if (maybeSave()) newDocument();
}

void MainWindow::openTriggered() {
  if (!maybeSave()) return;
  const QString start = documentPath_.empty() ? QString() : fromPath(baseDir_);
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open Hairstyle"), start, tr("HairFlow documents (*.json);;All files (*)"));
  if (!path.isEmpty()) openDocument(path);
}

bool MainWindow::saveTriggered() {
  if (documentPath_.empty()) return saveAsTriggered();
  return saveDocumentAs(documentPath());
}

bool MainWindow::saveAsTriggered() {
  const QString start =
      documentPath_.empty() ? QDir::homePath() + "/untitled.hairflow.json" : documentPath();
  QString path = QFileDialog::getSaveFileName(this, tr("Save Hairstyle As"), start,
                                              tr("HairFlow documents (*.json)"));
  if (path.isEmpty()) return false;
  if (QFileInfo(path).suffix().isEmpty()) path += ".json";
  return saveDocumentAs(path);
}

void MainWindow::openHeadTriggered() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open Head Mesh"), documentPath_.empty() ? QString() : fromPath(baseDir_),
      tr("Meshes (*.obj *.ply *.off *.stl);;All files (*)"));
  if (!path.isEmpty()) setHeadMesh(path);
}

void MainWindow::exportStrandsTriggered() {
  const QString vtp = tr("VTK PolyData (*.vtp)");
  const QString obj = tr("Wavefront OBJ (*.obj)");
  const QString hair = tr("Cem Yuksel hair (*.hair)");
  const QString usda = tr("USD ASCII (*.usda)");
  QString filter = vtp;
  const QString start = documentPath_.empty()
                            ? QDir::homePath() + "/strands.vtp"
                            : fromPath(documentPath_.parent_path() / documentPath_.stem()) + ".vtp";
  QString path = QFileDialog::getSaveFileName(
      this, tr("Export Strands"), start, QStringList{vtp, obj, hair, usda}.join(";;"), &filter);
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) {
    path += filter == obj ? ".obj" : filter == hair ? ".hair" : filter == usda ? ".usda" : ".vtp";
  }
  exportStrands(path);
}

void MainWindow::exportFieldTriggered() {
  const QString start = documentPath_.empty()
                            ? QDir::homePath() + "/field.vti"
                            : fromPath(documentPath_.parent_path() / documentPath_.stem()) + ".vti";
  QString path =
      QFileDialog::getSaveFileName(this, tr("Export Field"), start, tr("VTK ImageData (*.vti)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += ".vti";
  exportField(path);
}

void MainWindow::screenshotTriggered() {
  QString path = QFileDialog::getSaveFileName(
      this, tr("Save Screenshot"), QDir::homePath() + "/hairflow.png", tr("PNG images (*.png)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += ".png";
  saveScreenshot(path);
}

void MainWindow::deleteCurveTriggered() {
  const int index = curvesPanel_->currentCurve();
  if (index < 0 || index >= static_cast<int>(document_.curves.size())) return;
  pushDocument(withCurveRemoved(document_, static_cast<std::size_t>(index)),
               tr("Delete curve %1").arg(curveName(index)));
}

void MainWindow::aboutTriggered() {
  QDialog dialog(this);
  dialog.setWindowTitle(tr("About HairFlow"));
  auto* text = new QTextBrowser;
  text->setOpenExternalLinks(true);
  text->setHtml(aboutHtml());
  text->setFrameShape(QFrame::NoFrame);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  auto* layout = new QVBoxLayout(&dialog);
  layout->addWidget(text);
  layout->addWidget(buttons);
  dialog.resize(560, 620);
  dialog.exec();
}

bool MainWindow::maybeSave() {
  if (undoStack_->isClean()) return true;
  const auto answer = QMessageBox::warning(
      this, tr("Unsaved Changes"),
      tr("The hairstyle has unsaved changes.\nDo you want to save them?"),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Save) return saveTriggered();
  return answer == QMessageBox::Discard;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!maybeSave()) {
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

void MainWindow::addRecentFile(const QString& path) {
  QSettings settings;
  QStringList files = settings.value("recentFiles").toStringList();
  files.removeAll(path);
  files.prepend(path);
  while (files.size() > kMaxRecentFiles) files.removeLast();
  settings.setValue("recentFiles", files);
  updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
  recentMenu_->clear();
  const QStringList files = QSettings().value("recentFiles").toStringList();
  int number = 1;
  for (const QString& file : files) {
    QAction* action = recentMenu_->addAction(
        QStringLiteral("&%1 %2").arg(number++).arg(QFileInfo(file).fileName()));
    action->setToolTip(file);
    action->setStatusTip(QDir::toNativeSeparators(file));
    connect(action, &QAction::triggered, this, [this, file] {
      if (maybeSave()) openDocument(file);
    });
  }
  if (!files.isEmpty()) recentMenu_->addSeparator();
  QAction* clear = recentMenu_->addAction(tr("Clear Menu"), this, [this] {
    QSettings().remove("recentFiles");
    updateRecentMenu();
  });
  clear->setEnabled(!files.isEmpty());
}

void MainWindow::updateTitle() {
  const QString name =
      documentPath_.empty() ? tr("Untitled") : QFileInfo(documentPath()).fileName();
  setWindowTitle(QStringLiteral("%1[*] — HairFlow").arg(name));
  setWindowModified(!undoStack_->isClean());
}

void MainWindow::updateActions() {
  const bool haveResult = lastResult_ != nullptr;
  exportStrandsAction_->setEnabled(haveResult);
  exportFieldAction_->setEnabled(haveResult && lastResult_->field);
  screenshotAction_->setEnabled(true);
  deleteCurveAction_->setEnabled(curvesPanel_->currentCurve() >= 0);
}

void MainWindow::showError(const QString& message) {
  lastError_ = message;
  if (viewport_ != nullptr) viewport_->clearPendingStroke();
  statusBar()->clearMessage();  // a temporary message would be drawn over the error
  errorLabel_->setText(QStringLiteral("⚠ ") + message);
  errorLabel_->setToolTip(message);
  errorLabel_->show();
}

void MainWindow::showFileError(const QString& title, const QString& message) {
  showError(QString(message).replace('\n', ' '));
  // Window-modal but not blocking: no nested event loop, so nothing waits on the dialog.
  auto* box = new QMessageBox(QMessageBox::Warning, title, message, QMessageBox::Ok, this);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setWindowModality(Qt::WindowModal);
  box->open();
}

void MainWindow::clearError() {
  lastError_.clear();
  errorLabel_->clear();
  errorLabel_->hide();
}

QString MainWindow::curveName(int index) const {
  if (index < 0 || index >= static_cast<int>(document_.curves.size()))
    return QStringLiteral("#%1").arg(index);
  return QStringLiteral("#%1 %2").arg(index).arg(
      curveTypeLabel(document_.curves[static_cast<std::size_t>(index)].type));
}

}  // namespace hf::app
