// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>

class QAction;
class QDockWidget;

namespace hf::widgets {
class HairViewport;
}

namespace hf::app {

class TraceStepper;

// === The Trace menu (issue 11 §2)

/// \brief What the Trace menu's actions do: trace the selected master (the first selected wisp:
/// picked with the Pick tool or chosen in the Wisps panel) and step through its growth. Next
/// or previous with no trace yet starts on the selection; while tracing, selecting another
/// single wisp traces that one. The Growth Trace dock is raised when a trace starts.
class TraceMenu : public QObject {
  Q_OBJECT

 public:
  /// \brief The actions this menu drives (created by `createWindowActions`).
  struct Actions {
    QAction* start = nullptr;     ///< Trace Selected Master (Ctrl+T)
    QAction* next = nullptr;      ///< Next Step (])
    QAction* previous = nullptr;  ///< Previous Step ([)
    QAction* first = nullptr;     ///< First Step ({)
    QAction* last = nullptr;      ///< Last Step (})
    QAction* stop = nullptr;      ///< Stop Tracing
  };

  /// \brief Drives `stepper` from `actions` and `viewport`'s selection; raises `dock`.
  TraceMenu(TraceStepper& stepper, Actions actions, widgets::HairViewport* viewport,
            QDockWidget* dock, QObject* parent);

  /// \brief Traces the first selected wisp's master; false (an error emitted by the stepper)
  /// when nothing is selected or it cannot be traced.
  bool startOnSelection();

 private:
  void updateActions();
  /// Makes the docked Growth Trace panel tall enough to show the whole step (it opens as a tab
  /// under the parameters, a third of the window).
  void growDock();
  static constexpr int kDockTitleHeight = 30;

  TraceStepper& stepper_;
  Actions actions_;
  widgets::HairViewport* viewport_;
  QDockWidget* dock_;
};

}  // namespace hf::app
