// SPDX-License-Identifier: GPL-3.0-or-later
#include "fit_dialog.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>
#include <limits>

namespace hf::app {
namespace {

constexpr int kDefaultGuides = 100;

}  // namespace

FitDialog::FitDialog(std::size_t strands, double extent, double scale, QWidget* parent)
    : QDialog(parent), extent_(extent) {
  setWindowTitle(tr("Fit Hairstyle to Reference"));
  setObjectName("fitDialog");
  const int maxGuides =
      static_cast<int>(std::clamp<std::size_t>(strands, 1, std::numeric_limits<int>::max()));
  guides_ = new QSpinBox;
  guides_->setObjectName("fit.guides");
  guides_->setRange(1, maxGuides);
  guides_->setValue(std::min(kDefaultGuides, maxGuides));
  guides_->setToolTip(
      tr("Guide strands chosen over the scalp: each becomes one hairstyle curve "
         "and seeds one wisp"));
  scale_ = new QDoubleSpinBox;
  scale_->setObjectName("fit.scale");
  scale_->setDecimals(4);
  scale_->setRange(0.0001, 1000.0);
  scale_->setValue(scale);
  scale_->setToolTip(tr("The file's coordinates times this are metres (0.01 for centimetres)"));
  extentLabel_ = new QLabel;
  extentLabel_->setObjectName("fit.extent");
  extentLabel_->setWordWrap(true);

  auto* form = new QFormLayout;
  form->addRow(tr("&Guides"), guides_);
  form->addRow(tr("&Scale"), scale_);
  form->addRow(QString(), extentLabel_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("&Fit"));
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  auto* intro =
      new QLabel(tr("Choose guide strands spread over the scalp and make them the "
                    "curves of the document (undoable)."));
  intro->setWordWrap(true);
  layout->addWidget(intro);
  layout->addLayout(form);
  layout->addWidget(buttons);
  connect(scale_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this](double) { updateExtent(); });
  updateExtent();
}

FitOptions FitDialog::options() const {
  FitOptions options;
  options.guides = guides_->value();
  options.scale = scale_->value();
  return options;
}

void FitDialog::setOptions(int guides, double scale) {
  guides_->setValue(guides);
  scale_->setValue(scale);
}

void FitDialog::updateExtent() {
  extentLabel_->setText(tr("The reference is %1 file units across: %2 cm at this scale (a head "
                           "is about 20 cm).")
                            .arg(extent_, 0, 'g', 4)
                            .arg(100.0 * extent_ * scale_->value(), 0, 'f', 1));
}

}  // namespace hf::app
