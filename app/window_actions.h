// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QList>

class QAction;
class QActionGroup;
class QMenu;
class QObject;
class QUndoStack;
class QWidget;

namespace hf::app {

// === The window's actions

/// \brief Every action of the main window's menus and tool bars, with its object name
/// ("action.open", "tool.straight", "view.front"), text, icon, shortcut and tips; none is
/// connected (the window connects them).
struct WindowActions {
  QAction* newDocument = nullptr;
  QAction* open = nullptr;
  QAction* save = nullptr;
  QAction* saveAs = nullptr;
  QAction* openHead = nullptr;
  QAction* exportStrands = nullptr;
  QAction* exportField = nullptr;
  QAction* openReference = nullptr;   ///< issue 11 §4: reference strands beside the hair
  QAction* fitReference = nullptr;    ///< ... and a document fitted to them
  QAction* closeReference = nullptr;
  QAction* screenshot = nullptr;
  QAction* quit = nullptr;
  QAction* undo = nullptr;  ///< the undo stack's own
  QAction* redo = nullptr;
  QAction* deleteCurve = nullptr;  ///< shortcut only where the window adds the action
  QAction* regenerate = nullptr;
  QAction* cancel = nullptr;
  QAction* about = nullptr;
  QAction* traceStart = nullptr;     ///< issue 11 §2: trace the selected master's growth
  QAction* traceNext = nullptr;      ///< ] (starts on the selection when nothing is traced)
  QAction* tracePrevious = nullptr;  ///< [
  QAction* traceFirst = nullptr;     ///< {
  QAction* traceLast = nullptr;      ///< }
  QAction* traceStop = nullptr;
  QActionGroup* tools = nullptr;  ///< checkable, exclusive; data() is the `widgets::Tool`
  QList<QAction*> views;          ///< front, side, back, top, then reset (data() is the view)
};

/// \brief Creates the actions, owned by `owner`; the undo and redo actions are `stack`'s.
/// Icons are drawn in `owner`'s palette and style.
WindowActions createWindowActions(QWidget* owner, QUndoStack* stack);

/// \brief Adds the tool actions to a menu or tool bar, a separator between sketch and edit
/// tools.
void addToolActions(const WindowActions& actions, QWidget* container);

/// \brief Adds Open Reference Strands, Fit Hairstyle to Reference and Close Reference Strands
/// to the File menu, then a separator.
void addReferenceActions(const WindowActions& actions, QMenu* file);

/// \brief Fills the Trace menu: trace the selected master, next, previous, first and last
/// step, then Stop Tracing.
void addTraceActions(const WindowActions& actions, QMenu* trace);

}  // namespace hf::app
