// SPDX-License-Identifier: GPL-3.0-or-later
#include "reference_menu.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QStatusBar>

#include "fit_dialog.h"
#include "hf/widgets/hair_viewport.h"
#include "reference_fit.h"

namespace hf::app {

ReferenceMenu::ReferenceMenu(ReferenceFit& fit, Actions actions, widgets::HairViewport* viewport,
                             QStatusBar* bar, QWidget* window)
    : QObject(window), fit_(fit), actions_(actions), viewport_(viewport), window_(window) {
  label_ = new QLabel;
  label_->setObjectName("fitLabel");
  label_->setContentsMargins(8, 0, 8, 0);
  label_->setToolTip(
      tr("Distances from the reference strands to the hair grown from the fitted "
         "document and back: mean and 90th percentile"));
  label_->hide();
  bar->addPermanentWidget(label_);
  connect(actions_.open, &QAction::triggered, this, &ReferenceMenu::openReference);
  connect(actions_.fit, &QAction::triggered, this, &ReferenceMenu::fitToReference);
  connect(actions_.clear, &QAction::triggered, &fit_, &ReferenceFit::clear);
  connect(&fit_, &ReferenceFit::referenceChanged, this,
          [this](const std::shared_ptr<const StrandSet>& strands) {
            viewport_->scene().setReferenceStrands(strands);
            // Framed with the hair at once (from the same side): strands in another place
            // or scale than the head would otherwise be off screen.
            if (strands) {
              viewport_->resetCamera();
            } else {
              viewport_->renderNow();
            }
            label_->hide();
            updateActions();
          });
  connect(&fit_, &ReferenceFit::fitStarted, this, [this] {
    label_->hide();
    updateActions();
  });
  connect(&fit_, &ReferenceFit::fitFinished, this, &ReferenceMenu::updateActions);
  connect(&fit_, &ReferenceFit::distancesMeasured, this, [this](const FitDistances& d) {
    label_->setText(ReferenceFit::describe(d));
    label_->show();
    updateActions();
  });
  updateActions();
}

void ReferenceMenu::openReference() {
  const QString folder = fit_.loaded() ? QFileInfo(fit_.path()).absolutePath() : QString();
  const QString path =
      QFileDialog::getOpenFileName(window_, tr("Open Reference Strands"), folder,
                                   tr("Strands (*.hair *.obj *.vtp *.usda *.usd);;All files (*)"));
  if (!path.isEmpty()) fit_.open(path);
}

void ReferenceMenu::fitToReference() {
  if (dialog_ || !fit_.loaded()) return;
  const auto raw = fit_.rawStrands();
  dialog_ = new FitDialog(raw->strandCount(), fit_.rawExtent(), fit_.scale(), window_);
  dialog_->setAttribute(Qt::WA_DeleteOnClose);
  dialog_->setWindowModality(Qt::WindowModal);
  connect(dialog_, &QDialog::accepted, this, [this] {
    if (dialog_) fit_.fit(dialog_->options());
  });
  dialog_->open();
}

FitDialog* ReferenceMenu::fitDialog() const { return dialog_.data(); }

void ReferenceMenu::updateActions() {
  actions_.fit->setEnabled(fit_.loaded() && !fit_.busy());
  actions_.clear->setEnabled(fit_.loaded());
}

}  // namespace hf::app
