// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QIcon>
#include <QPalette>
#include <QString>

namespace hf::widgets {
enum class Tool;
}  // namespace hf::widgets

namespace hf::app {

// === Icons and hints of the tools and views (drawn, so the tool bars need no image files)

/// \brief The tool bar icon of `tool`: 24 x 24 logical pixels drawn at 48 x 48, in `palette`'s
/// ink.
QIcon toolIcon(widgets::Tool tool, const QPalette& palette);
/// \brief A small cube with the face the camera looks at filled: `view` is "front", "side",
/// "back" (crossed face), "top" or "reset" (framed).
QIcon viewIcon(const QString& view, const QPalette& palette);
/// \brief One sentence on how to use `tool` (tool tip and status bar).
QString toolHint(widgets::Tool tool);

}  // namespace hf::app
