// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QPointer>

class QAction;
class QLabel;
class QStatusBar;
class QWidget;

namespace hf::widgets {
class HairViewport;
}

namespace hf::app {

class FitDialog;
class ReferenceFit;

// === File > Open Reference Strands… and Fit Hairstyle to Reference… (issue 11 §4)

/// \brief What the reference actions do: ask (a file dialog, the fit dialog), then call
/// `ReferenceFit`; the viewport's reference layer follows its strands, and the status bar's
/// `fitLabel` shows the last fit's distances until the reference changes.
class ReferenceMenu : public QObject {
  Q_OBJECT

 public:
  /// \brief The actions this menu drives (created by `createWindowActions`).
  struct Actions {
    QAction* open = nullptr;   ///< File > Open Reference Strands…
    QAction* fit = nullptr;    ///< File > Fit Hairstyle to Reference…
    QAction* clear = nullptr;  ///< File > Close Reference Strands
  };

  /// \brief Drives `fit` from `actions`, with dialogs over `window`; draws the reference in
  /// `viewport` and adds the distances label to `bar`.
  ReferenceMenu(ReferenceFit& fit, Actions actions, widgets::HairViewport* viewport,
                QStatusBar* bar, QWidget* window);

  /// \brief Open Reference Strands…: a strand file chosen in a dialog.
  void openReference();
  /// \brief Fit Hairstyle to Reference…: opens the fit dialog (window-modal, not blocking);
  /// its Fit button starts the fit.
  void fitToReference();
  /// \brief The fit dialog while it is open (for tests), else null.
  FitDialog* fitDialog() const;
  /// \brief The status bar label with the last fit's distances (hidden when there are none).
  QLabel* fitLabel() const noexcept { return label_; }

 private:
  void updateActions();

  ReferenceFit& fit_;
  Actions actions_;
  widgets::HairViewport* viewport_;
  QWidget* window_;
  QLabel* label_ = nullptr;
  QPointer<FitDialog> dialog_;
};

}  // namespace hf::app
