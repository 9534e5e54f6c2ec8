// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

class QDialog;
class QWidget;

namespace hf::app {

// === The About box

/// \brief The About box's text: version, the paper, the licence, the heads' attributions and
/// the libraries with their licences.
QString aboutHtml();
/// \brief The About box (not shown): `aboutHtml` in a text browser with a Close button.
QDialog* makeAboutDialog(QWidget* parent);
/// \brief Shows the About box modally until it is closed.
void showAboutDialog(QWidget* parent);

}  // namespace hf::app
