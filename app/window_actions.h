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
  QActionGroup* tools = nullptr;  ///< checkable, exclusive; data() is the `widgets::Tool`
  QList<QAction*> views;          ///< front, side, back, top, then reset (data() is the view)
};

/// \brief Creates the actions, owned by `owner`; the undo and redo actions are `stack`'s.
/// Icons are drawn in `owner`'s palette and style.
WindowActions createWindowActions(QWidget* owner, QUndoStack* stack);

/// \brief Adds the tool actions to a menu or tool bar, a separator between sketch and edit
/// tools.
void addToolActions(const WindowActions& actions, QWidget* container);

}  // namespace hf::app
