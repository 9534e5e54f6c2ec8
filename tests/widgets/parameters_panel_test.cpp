// SPDX-License-Identifier: GPL-3.0-or-later
// ParametersPanel tests type into its editors with QTest: every range, suffix and tooltip is the
// parameter table's, and a refused value is said in one line, never reverted silently. Like the
// other widgets tests they share one QApplication and skip without an X display.
#include "hf/widgets/parameters_panel.h"

#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QTest>
#include <cmath>
#include <limits>

#include "hf/document/document_changes.h"
#include "hf/document/parameters.h"
#include "qt_fixture.h"

namespace {

using hf::Parameter;
using hf::ParameterType;
using hf::widgets::ParametersPanel;

class ParametersPanelTest : public hf::test::PanelTest<ParametersPanel, 360, 900> {
 protected:
  QString name(const Parameter& p) const {
    return QStringLiteral("param.") + QString::fromUtf8(p.key.data(), static_cast<int>(p.key.size()));
  }
  QDoubleSpinBox* number(const Parameter& p) const { return panel_->findChild<QDoubleSpinBox*>(name(p)); }
  QSpinBox* integer(const Parameter& p) const { return panel_->findChild<QSpinBox*>(name(p)); }

  /// Counts documentEdited (QSignalSpy cannot hold a HairstyleDocument argument).
  struct EditCount {
    int value = 0;
    explicit EditCount(ParametersPanel& panel) {
      QObject::connect(&panel, &ParametersPanel::documentEdited, [this](const hf::HairstyleDocument&) { ++value; });
    }
    int count() const { return value; }
  };

  /// Types `text` into `box` (replacing its text) and presses Enter.
  static void type(QAbstractSpinBox* box, const QString& text) {
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, text);
    QTest::keyClick(box, Qt::Key_Return);
  }
};

double shownScale(const Parameter& p) { return p.unit == hf::Unit::Metres ? 1000.0 : 1.0; }

TEST_F(ParametersPanelTest, SpinBoxRangesSuffixesAndTooltipsAreTheTables) {
  int numbers = 0;
  int integers = 0;
  for (const hf::ParameterSection& section : hf::kParameterSections) {
    for (const Parameter* p : section.parameters) {
      const QString key = QString::fromUtf8(p->key.data(), static_cast<int>(p->key.size()));
      if (p->type == ParameterType::Number) {
        QDoubleSpinBox* box = number(*p);
        ASSERT_NE(box, nullptr) << p->key;
        const hf::Bound range = p->range.scaled(shownScale(*p));
        const double tick = std::pow(10.0, -box->decimals());
        if (std::isinf(range.lo)) {
          EXPECT_EQ(box->minimum(), -std::numeric_limits<double>::max()) << p->key;
        } else if (range.loOpen) {
          // An open end: the nearest shown value inside it.
          EXPECT_NEAR(box->minimum(), range.lo + tick, tick * 1e-6) << p->key;
        } else {
          EXPECT_EQ(box->minimum(), range.lo) << p->key;
        }
        if (std::isinf(range.hi)) {
          EXPECT_EQ(box->maximum(), std::numeric_limits<double>::max()) << p->key;
        } else {
          EXPECT_EQ(box->maximum(), range.hiOpen ? range.hi - tick : range.hi) << p->key;
        }
        const QString unit = p->unit == hf::Unit::Metres ? QStringLiteral(" mm")
                             : p->unit == hf::Unit::Degrees ? QStringLiteral(" °") : QString();
        EXPECT_EQ(box->suffix(), unit) << p->key;
        EXPECT_TRUE(box->toolTip().startsWith(QString::fromUtf8(p->meaning.data(), static_cast<int>(p->meaning.size()))))
            << box->toolTip().toStdString();
        EXPECT_TRUE(box->toolTip().contains(QStringLiteral("Range: "))) << p->key;
        EXPECT_TRUE(box->toolTip().endsWith(QStringLiteral("Document key: ") + key)) << p->key;
        ++numbers;
      } else if (p->type == ParameterType::Integer) {
        QSpinBox* box = integer(*p);
        ASSERT_NE(box, nullptr) << p->key;
        EXPECT_EQ(box->minimum(), static_cast<int>(p->range.lo)) << p->key;
        EXPECT_EQ(box->maximum(), std::isinf(p->range.hi) ? std::numeric_limits<int>::max()
                                                          : static_cast<int>(p->range.hi))
            << p->key;
        EXPECT_TRUE(box->toolTip().contains(QStringLiteral("Range: ") + QString::fromStdString(hf::rangeText(*p))))
            << box->toolTip().toStdString();
        ++integers;
      } else if (p != &hf::params::kScalpMesh) {  // a separate scalp mesh is set in the file only
        EXPECT_NE(panel_->findChild<QWidget*>(name(*p)), nullptr) << p->key;
      }
    }
  }
  EXPECT_EQ(numbers, 12);
  EXPECT_EQ(integers, 4);
  EXPECT_EQ(number(hf::params::kGridCell)->toolTip(),
            QStringLiteral("Node spacing of the field grid\nRange: > 0 mm\n\nDocument key: grid.cell"));
  EXPECT_EQ(number(hf::params::kTieOffset)->toolTip().split('\n')[1], QStringLiteral("Range: [0, 1000] mm"));
}

// Issue 10: a cell of 0.1 mm reverted silently (the box stopped at 0.5 mm); now any cell the
// document accepts can be typed, and core's grid limit is the app's one-line error.
TEST_F(ParametersPanelTest, ACellOfATenthOfAMillimetreIsAccepted) {
  EditCount edited(*panel_);
  type(number(hf::params::kGridCell), QStringLiteral("0.1"));
  ASSERT_EQ(edited.count(), 1);
  EXPECT_NEAR(panel_->document().grid.cell, 0.0001, 1e-12);
  EXPECT_TRUE(panel_->message().isEmpty()) << panel_->message().toStdString();
}

TEST_F(ParametersPanelTest, AValueOutsideTheRangeIsRefusedInOneLine) {
  EditCount edited(*panel_);
  QDoubleSpinBox* cell = number(hf::params::kGridCell);
  type(cell, QStringLiteral("0"));
  EXPECT_EQ(edited.count(), 0);
  EXPECT_EQ(panel_->document().grid.cell, hf::params::kGridCell.defaultValue);
  EXPECT_EQ(panel_->message(), QStringLiteral("grid.cell: 0 mm is out of range (> 0 mm); kept 8.00 mm"));
  EXPECT_FALSE(panel_->message().contains('\n'));
  // The next accepted edit clears it.
  type(cell, QStringLiteral("9"));
  EXPECT_EQ(edited.count(), 1);
  EXPECT_TRUE(panel_->message().isEmpty());
}

TEST_F(ParametersPanelTest, WhatCoreRefusesBeyondAKeysRangeIsSaidNotReverted) {
  EditCount edited(*panel_);
  // 100 wisps x 100000 strands is within each key's range but over 2,000,000 strands.
  type(integer(hf::params::kWispStrands), QStringLiteral("100000"));
  ASSERT_EQ(edited.count(), 1);
  EXPECT_EQ(panel_->document().wisps.strands, 100000);
  EXPECT_EQ(panel_->message(),
            QStringLiteral("wisps: count x strands must not exceed 2,000,000, got 10000000"));
  panel_->setDocument(hf::HairstyleDocument{});
  EXPECT_TRUE(panel_->message().isEmpty());
}

TEST_F(ParametersPanelTest, AnEditChangesOnlyItsParameterInStoredUnits) {
  EditCount edited(*panel_);
  type(number(hf::params::kTieOffset), QStringLiteral("45"));
  ASSERT_EQ(edited.count(), 1);
  hf::HairstyleDocument expected;
  expected.field.tieOffset = 0.045;
  EXPECT_EQ(panel_->document(), expected);
  type(integer(hf::params::kMaxNodes), QStringLiteral("80"));
  expected.growth.maxNodes = 80;
  EXPECT_EQ(panel_->document(), expected);
}

TEST_F(ParametersPanelTest, TheFieldMethodIsAComboBoxOfItsChoices) {
  auto* method = panel_->findChild<QComboBox*>(name(hf::params::kFieldMethod));
  ASSERT_NE(method, nullptr);
  ASSERT_EQ(method->count(), 2);
  EXPECT_EQ(method->currentIndex(), 0);  // the default, propagation
  EXPECT_TRUE(method->toolTip().contains(QStringLiteral("field.method")));
  EditCount edited(*panel_);
  method->setFocus();
  QTest::keyClick(method, Qt::Key_Down);  // activates the next item, "laplace"
  ASSERT_EQ(edited.count(), 1);
  hf::HairstyleDocument expected;
  expected.field.method = hf::FieldMethod::Laplace;
  EXPECT_EQ(panel_->document(), expected);
  EXPECT_EQ(hf::changedParameter(hf::HairstyleDocument{}, panel_->document()), std::string("field.method"));
  panel_->setDocument(hf::HairstyleDocument{});  // a new document shows its own method
  EXPECT_EQ(method->currentIndex(), 0);
  panel_->setDocument(expected);
  EXPECT_EQ(method->currentIndex(), 1);
}

}  // namespace
