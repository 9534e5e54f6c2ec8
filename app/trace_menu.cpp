// SPDX-License-Identifier: GPL-3.0-or-later
#include "trace_menu.h"

#include <QAction>
#include <QDockWidget>
#include <QMainWindow>
#include <QScrollArea>
#include <algorithm>

#include "hf/widgets/hair_viewport.h"
#include "trace_stepper.h"

namespace hf::app {

TraceMenu::TraceMenu(TraceStepper& stepper, Actions actions, widgets::HairViewport* viewport,
                     QDockWidget* dock, QObject* parent)
    : QObject(parent), stepper_(stepper), actions_(actions), viewport_(viewport), dock_(dock) {
  connect(actions_.start, &QAction::triggered, this, [this] { startOnSelection(); });
  // Stepping with no trace yet starts on the selection, at step 0.
  connect(actions_.next, &QAction::triggered, this, [this] {
    if (stepper_.active()) {
      stepper_.next();
    } else {
      startOnSelection();
    }
  });
  connect(actions_.previous, &QAction::triggered, this, [this] {
    if (stepper_.active()) {
      stepper_.previous();
    } else {
      startOnSelection();
    }
  });
  connect(actions_.first, &QAction::triggered, &stepper_, &TraceStepper::first);
  connect(actions_.last, &QAction::triggered, &stepper_, &TraceStepper::last);
  connect(actions_.stop, &QAction::triggered, &stepper_, &TraceStepper::stop);
  connect(viewport_, &widgets::HairViewport::selectionChanged, this,
          [this](const std::vector<std::int32_t>& wisps) {
            if (stepper_.active() && wisps.size() == 1 && wisps.front() != stepper_.wisp()) {
              stepper_.traceWisp(wisps.front());
            }
          });
  connect(&stepper_, &TraceStepper::wispChanged, this, [this](std::int32_t wisp) {
    if (wisp >= 0) {
      dock_->show();
      dock_->raise();
      growDock();
    }
    updateActions();
  });
  updateActions();
}

bool TraceMenu::startOnSelection() {
  const auto& selection = viewport_->selection();
  if (selection.empty()) {
    // The stepper words the refusal (status bar).
    return stepper_.traceWisp(-1);
  }
  return stepper_.traceWisp(selection.front());
}

void TraceMenu::updateActions() {
  const bool on = stepper_.active();
  actions_.first->setEnabled(on);
  actions_.last->setEnabled(on);
  actions_.stop->setEnabled(on);
}

void TraceMenu::growDock() {
  auto* window = qobject_cast<QMainWindow*>(dock_->parentWidget());
  if (window == nullptr || dock_->isFloating()) return;
  // The inspector's step, projection and weights table at once, up to 70 % of the window: the
  // dock shares its column with the parameters, which keep the rest.
  QWidget* content = dock_->widget();
  if (auto* scroll = qobject_cast<QScrollArea*>(content); scroll && scroll->widget()) content = scroll->widget();
  const int wanted = std::min(content->sizeHint().height() + kDockTitleHeight, window->height() * 7 / 10);
  if (dock_->height() < wanted) window->resizeDocks({dock_}, {wanted}, Qt::Vertical);
}

}  // namespace hf::app
