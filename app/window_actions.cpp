// SPDX-License-Identifier: GPL-3.0-or-later
#include "window_actions.h"

#include <QAction>
#include <QActionGroup>
#include <QCoreApplication>
#include <QKeySequence>
#include <QMenu>
#include <QStyle>
#include <QUndoStack>
#include <QWidget>

#include "hf/widgets/hair_viewport.h"
#include "tool_icons.h"

namespace hf::app {
namespace {

using widgets::Tool;

QString tr(const char* text) { return QCoreApplication::translate("hf::app::MainWindow", text); }

QAction* makeAction(QWidget* owner, const QIcon& icon, const QString& text, const char* name,
                    const QKeySequence& key, const QString& tip = {}) {
  auto* action = new QAction(icon, text, owner);
  action->setObjectName(QString::fromLatin1(name));
  if (!key.isEmpty()) action->setShortcut(key);
  if (!tip.isEmpty()) action->setStatusTip(tip);
  return action;
}

void createFileActions(WindowActions& a, QWidget* owner) {
  const QStyle* s = owner->style();
  a.newDocument = makeAction(owner, s->standardIcon(QStyle::SP_FileIcon), tr("&New"),
                             "action.new", QKeySequence::New,
                             tr("Start an empty hairstyle on the built-in head"));
  a.open = makeAction(owner, s->standardIcon(QStyle::SP_DialogOpenButton), tr("&Open…"),
                      "action.open", QKeySequence::Open, tr("Open a hairstyle document"));
  a.save = makeAction(owner, s->standardIcon(QStyle::SP_DialogSaveButton), tr("&Save"),
                      "action.save", QKeySequence::Save);
  a.saveAs = makeAction(owner, {}, tr("Save &As…"), "action.saveAs", QKeySequence::SaveAs);
  a.openHead = makeAction(owner, {}, tr("Open &Head…"), "action.openHead",
                          QKeySequence(QStringLiteral("Ctrl+Shift+O")),
                          tr("Use a head mesh (OBJ, PLY, OFF, STL)"));
  a.exportStrands = makeAction(owner, {}, tr("Export &Strands…"), "action.exportStrands",
                               QKeySequence(QStringLiteral("Ctrl+E")));
  a.exportField = makeAction(owner, {}, tr("Export &Field…"), "action.exportField",
                             QKeySequence(QStringLiteral("Ctrl+Shift+E")));
  a.openReference =
      makeAction(owner, {}, tr("Open &Reference Strands…"), "action.openReference",
                 QKeySequence(QStringLiteral("Ctrl+Shift+R")),
                 tr("Show strands of a .hair, .obj, .vtp or .usda file beside the grown hair"));
  a.fitReference = makeAction(owner, {}, tr("&Fit Hairstyle to Reference…"),
                              "action.fitReference", {},
                              tr("Replace the curves by guides chosen among the reference strands"));
  a.closeReference = makeAction(owner, {}, tr("C&lose Reference Strands"), "action.closeReference",
                                {});
  a.screenshot = makeAction(owner, {}, tr("Save Screens&hot…"), "action.screenshot",
                            QKeySequence(Qt::Key_F12));
  a.quit = makeAction(owner, {}, tr("&Quit"), "action.quit", QKeySequence::Quit);
  a.quit->setMenuRole(QAction::QuitRole);
}

void createEditActions(WindowActions& a, QWidget* owner, QUndoStack* stack) {
  const QStyle* s = owner->style();
  a.undo = stack->createUndoAction(owner, tr("&Undo"));
  a.undo->setObjectName("action.undo");
  a.undo->setShortcut(QKeySequence::Undo);
  a.undo->setIcon(s->standardIcon(QStyle::SP_ArrowBack));
  a.redo = stack->createRedoAction(owner, tr("&Redo"));
  a.redo->setObjectName("action.redo");
  a.redo->setShortcuts(
      {QKeySequence(QStringLiteral("Ctrl+Shift+Z")), QKeySequence(QStringLiteral("Ctrl+Y"))});
  a.redo->setIcon(s->standardIcon(QStyle::SP_ArrowForward));
  a.deleteCurve = makeAction(owner, s->standardIcon(QStyle::SP_TrashIcon), tr("&Delete Curve"),
                             "action.deleteCurve", QKeySequence::Delete);
  // Only where a curve is what Delete would mean: the widgets the window adds the action to.
  a.deleteCurve->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  a.regenerate = makeAction(owner, s->standardIcon(QStyle::SP_BrowserReload), tr("Re&generate"),
                            "action.regenerate", QKeySequence(Qt::Key_F5),
                            tr("Run the pipeline again for the current document"));
  a.cancel = makeAction(owner, s->standardIcon(QStyle::SP_BrowserStop),
                        tr("&Cancel Generation"), "action.cancel", QKeySequence(Qt::Key_Escape));
  a.cancel->setEnabled(false);
  a.about = makeAction(owner, {}, tr("&About HairFlow"), "action.about", {});
  a.about->setMenuRole(QAction::AboutRole);
}

void createTraceActions(WindowActions& a, QWidget* owner) {
  const QStyle* s = owner->style();
  a.traceStart = makeAction(owner, {}, tr("&Trace Selected Master"), "action.traceStart",
                            QKeySequence(QStringLiteral("Ctrl+T")),
                            tr("Step through the growth of the selected wisp's master (§1.2)"));
  a.traceNext = makeAction(owner, s->standardIcon(QStyle::SP_MediaSeekForward), tr("&Next Step"),
                           "action.traceNext", QKeySequence(Qt::Key_BracketRight),
                           tr("The next node of the traced master"));
  a.tracePrevious =
      makeAction(owner, s->standardIcon(QStyle::SP_MediaSeekBackward), tr("&Previous Step"),
                 "action.tracePrevious", QKeySequence(Qt::Key_BracketLeft),
                 tr("The previous node of the traced master"));
  a.traceFirst = makeAction(owner, s->standardIcon(QStyle::SP_MediaSkipBackward),
                            tr("&First Step"), "action.traceFirst",
                            QKeySequence(QStringLiteral("{")), tr("The root"));
  a.traceLast = makeAction(owner, s->standardIcon(QStyle::SP_MediaSkipForward), tr("&Last Step"),
                           "action.traceLast", QKeySequence(QStringLiteral("}")),
                           tr("The last node, where growth stopped, and why"));
  a.traceStop = makeAction(owner, {}, tr("&Stop Tracing"), "action.traceStop", {});
}

void createToolActions(WindowActions& a, QWidget* owner) {
  a.tools = new QActionGroup(owner);
  a.tools->setExclusive(true);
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
    auto* action = new QAction(toolIcon(info.tool, owner->palette()), info.text, a.tools);
    action->setCheckable(true);
    action->setShortcut(QKeySequence(info.key));
    action->setData(static_cast<int>(info.tool));
    action->setObjectName(QStringLiteral("tool.") + QString::fromLatin1(info.name));
    action->setToolTip(QStringLiteral("%1 (%2)<br><small>%3</small>")
                           .arg(info.text,
                                QKeySequence(info.key).toString(QKeySequence::NativeText),
                                toolHint(info.tool)));
    action->setStatusTip(toolHint(info.tool));
  }
}

void createViewActions(WindowActions& a, QWidget* owner) {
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
    auto* action = new QAction(viewIcon(info.name, owner->palette()), info.text, owner);
    action->setObjectName(QStringLiteral("view.") + info.name);
    action->setShortcut(info.key);
    action->setData(info.name);
    action->setToolTip(
        QStringLiteral("%1 view (%2)").arg(info.text, info.key.toString(QKeySequence::NativeText)));
    a.views.push_back(action);
  }
  auto* reset = new QAction(viewIcon("reset", owner->palette()), tr("Reset Camera"), owner);
  reset->setObjectName("view.reset");
  reset->setShortcut(QKeySequence(Qt::Key_Home));
  reset->setData(QStringLiteral("reset"));
  reset->setToolTip(tr("Frame everything from the current direction (Home)"));
  a.views.push_back(reset);
}

}  // namespace

WindowActions createWindowActions(QWidget* owner, QUndoStack* stack) {
  WindowActions actions;
  createFileActions(actions, owner);
  createEditActions(actions, owner, stack);
  createToolActions(actions, owner);
  createViewActions(actions, owner);
  createTraceActions(actions, owner);
  return actions;
}

void addToolActions(const WindowActions& actions, QWidget* container) {
  for (QAction* action : actions.tools->actions()) {
    if (action->data().toInt() == static_cast<int>(Tool::Lasso)) {
      auto* separator = new QAction(container);
      separator->setSeparator(true);
      container->addAction(separator);
    }
    container->addAction(action);
  }
}

void addReferenceActions(const WindowActions& actions, QMenu* file) {
  file->addActions({actions.openReference, actions.fitReference, actions.closeReference});
  file->addSeparator();
}

void addTraceActions(const WindowActions& actions, QMenu* trace) {
  trace->addActions({actions.traceStart, actions.traceNext, actions.tracePrevious,
                     actions.traceFirst, actions.traceLast});
  trace->addSeparator();
  trace->addAction(actions.traceStop);
}

}  // namespace hf::app
