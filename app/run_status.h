// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QString>

class QAction;
class QLabel;
class QProgressBar;
class QStatusBar;
class QTimer;
class QToolButton;

namespace hf::app {

class PipelineRunner;

// === The status bar's permanent widgets

/// \brief The status bar's error label (left), and the progress bar, cancel button and result
/// summary (right). The progress bar and cancel button show only while a run has taken longer
/// than `kProgressDelayMs`.
class RunStatus : public QObject {
  Q_OBJECT

 public:
  /// \brief Adds the widgets to `bar`; the progress follows `runner`, the button is `cancel`.
  RunStatus(QStatusBar* bar, const PipelineRunner& runner, QAction* cancel);

  /// \brief Shows `message` as the error (clearing any passing message drawn over it).
  void showError(const QString& message);
  /// \brief Hides the error.
  void clearError();
  /// \brief The runner's busy state changed.
  void setBusy(bool busy);
  /// \brief "N strands · M nodes · T ms", the result presenter's.
  QLabel* summaryLabel() const noexcept { return summary_; }

  static constexpr int kProgressDelayMs = 300;  ///< shorter runs never show a progress bar

 private:
  void tick();

  QStatusBar* bar_;
  const PipelineRunner& runner_;
  QLabel* error_ = nullptr;
  QLabel* summary_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QToolButton* cancel_ = nullptr;
  QTimer* timer_ = nullptr;
};

}  // namespace hf::app
