// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>
#include <QWidget>
#include <functional>
#include <vector>

#include "hf/document/hairstyle_document.h"

class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLayout;
class QLineEdit;
class QTableWidget;

namespace hf::widgets {

// === Parameters panel

/// \brief A form of every generation parameter of the document: the head's scale and hairline
/// rule, the grid (cell, padding), the field (its method, σ of equation (1), the sampling of equation (2),
/// the ponytail tie offset), growth (l, s, maximum nodes), wisps (K, N, density, L, the
/// deviation d(s) as editable knots or an a·s + b line, twist θ) and the seed.
///
/// Every editor's range, unit and tooltip (meaning, range, key) come from the parameter table
/// (hf/document/parameters.h); a spin box's range is the table's (an open end is the nearest
/// shown value inside it). Lengths are shown in millimetres and stored in metres. Nothing is
/// reverted silently: typed text a box refuses, and a document core would refuse beyond a key's
/// own range (validateDocument), are said in one line at the top (`message()`).
/// It holds a copy of the document only
/// to build edited copies: each finished edit (Enter, focus out, an arrow step) emits
/// `documentEdited` with a copy in which only that parameter changed, and the application decides
/// whether to apply it. Each editor's objectName is `param.<document key>` ("param.grid.cell").
class ParametersPanel : public QWidget {
  Q_OBJECT

 public:
  /// \brief The form, filled from a default document.
  explicit ParametersPanel(QWidget* parent = nullptr);
  ~ParametersPanel() override;

  /// \brief Fills the form from `document` without emitting anything.
  void setDocument(const HairstyleDocument& document);
  /// \brief The document the form shows.
  const HairstyleDocument& document() const noexcept { return document_; }
  /// \brief The one-line message the form shows (a refused value, or why core would refuse the
  /// document), or empty.
  QString message() const;

 signals:
  /// \brief The user finished editing one parameter; `document` is the edited copy.
  void documentEdited(const hf::HairstyleDocument& document);
  /// \brief The user asked to choose a head mesh file (the "…" button next to the head).
  void openHeadRequested();

 protected:
  /// \brief Lets the wheel scroll the panel instead of changing an editor without focus.
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void prepare(QWidget* editor, const Parameter& parameter, bool ignoreWheel = true);
  template <class Rows>
  void addRows(QFormLayout* form, const Rows& rows);
  void addNumber(QFormLayout* form, const Parameter& parameter, const QString& label, int decimals,
                 double step);
  void addInteger(QFormLayout* form, const Parameter& parameter, const QString& label);
  void addHeadRows(QFormLayout* form);
  /// A combo box for a Choice parameter: `items` shows its choices, in the table's order.
  void addChoice(QFormLayout* form, const Parameter& parameter, const QString& label, const QStringList& items);
  void addDeviation(QFormLayout* form);
  QLayout* deviationButtons();
  static void addKnotTo(HairstyleDocument& document);
  void addSeed(QFormLayout* form);
  void alignLabels(QWidget* content);
  void refuse(const Parameter& parameter, const QString& input, const QString& kept);
  void showMessage(const QString& text);
  void edit(const std::function<void(HairstyleDocument&)>& change);
  void fillDeviation();
  void readDeviationTable();

  HairstyleDocument document_;
  std::vector<std::function<void()>> fillers_;
  bool filling_ = false;
  QLabel* message_ = nullptr;
  QLabel* headMesh_ = nullptr;
  QTableWidget* knots_ = nullptr;
  QWidget* plot_ = nullptr;
  QDoubleSpinBox* lineA_ = nullptr;
  QDoubleSpinBox* lineB_ = nullptr;
  QLineEdit* seed_ = nullptr;
};

}  // namespace hf::widgets
