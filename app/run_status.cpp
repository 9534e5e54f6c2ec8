// SPDX-License-Identifier: GPL-3.0-or-later
#include "run_status.h"

#include <QAction>
#include <QCoreApplication>
#include <QLabel>
#include <QProgressBar>
#include <QStatusBar>
#include <QTimer>
#include <QToolButton>
#include <cmath>

#include "pipeline_runner.h"

namespace hf::app {

RunStatus::RunStatus(QStatusBar* bar, const PipelineRunner& runner, QAction* cancel)
    : QObject(bar), bar_(bar), runner_(runner) {
  error_ = new QLabel;
  error_->setObjectName("errorLabel");
  error_->setStyleSheet("QLabel { color: #b00020; font-weight: 600; padding: 0 6px; }");
  error_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  error_->hide();
  summary_ = new QLabel;
  summary_->setObjectName("summaryLabel");
  summary_->setContentsMargins(8, 0, 8, 0);
  progress_ = new QProgressBar;
  progress_->setObjectName("progressBar");
  progress_->setRange(0, 100);
  progress_->setMaximumWidth(180);
  progress_->setMaximumHeight(16);
  progress_->setFormat(QCoreApplication::translate("hf::app::MainWindow", "Generating… %p%"));
  progress_->hide();
  cancel_ = new QToolButton;
  cancel_->setObjectName("cancelButton");
  cancel_->setDefaultAction(cancel);
  cancel_->setToolButtonStyle(Qt::ToolButtonIconOnly);
  cancel_->setAutoRaise(true);
  cancel_->hide();
  bar->addWidget(error_, 1);
  bar->addPermanentWidget(progress_);
  bar->addPermanentWidget(cancel_);
  bar->addPermanentWidget(summary_);
  timer_ = new QTimer(this);
  timer_->setInterval(100);
  connect(timer_, &QTimer::timeout, this, &RunStatus::tick);
}

void RunStatus::showError(const QString& message) {
  bar_->clearMessage();  // a temporary message would be drawn over the error
  error_->setText(QStringLiteral("⚠ ") + message);
  error_->setToolTip(message);
  error_->show();
}

void RunStatus::clearError() {
  error_->clear();
  error_->hide();
}

void RunStatus::setBusy(bool busy) {
  if (busy) {
    timer_->start();
    return;
  }
  timer_->stop();
  progress_->hide();
  cancel_->hide();
}

void RunStatus::tick() {
  if (!runner_.busy() || runner_.elapsedMilliseconds() < kProgressDelayMs) return;
  progress_->setValue(static_cast<int>(std::lround(100.0 * runner_.progress())));
  progress_->show();
  cancel_->show();
}

}  // namespace hf::app
