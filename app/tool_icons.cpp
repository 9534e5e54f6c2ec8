// SPDX-License-Identifier: GPL-3.0-or-later
#include "tool_icons.h"

#include <QColor>
#include <QCoreApplication>
#include <QPainter>
#include <QPainterPath>
#include <QPixmap>
#include <cmath>
#include <functional>
#include <numbers>

#include "hf/widgets/hair_viewport.h"

namespace hf::app {
namespace {

using widgets::Tool;

QString tr(const char* text) { return QCoreApplication::translate("hf::app::MainWindow", text); }

QIcon paintedIcon(const std::function<void(QPainter&)>& draw) {
  QPixmap pixmap(48, 48);
  pixmap.fill(Qt::transparent);
  QPainter p(&pixmap);
  p.setRenderHint(QPainter::Antialiasing);
  p.scale(2.0, 2.0);
  draw(p);
  return QIcon(pixmap);
}

// --- One painter per tool, on a 24 x 24 canvas. `ink` is the palette's text colour.

/// The head seen from above, behind the sketch tools' strokes.
void drawScalp(QPainter& p, const QColor& ink) {
  const QColor head = QColor(214, 190, 172);
  p.setPen(QPen(ink.lighter(250), 1.0));
  p.setBrush(head);
  p.drawEllipse(QRectF(2.5, 3.5, 14, 14));
}

void drawNavigate(QPainter& p, const QColor& ink, const QPalette& /*palette*/) {
  p.setPen(QPen(ink, 2.0, Qt::SolidLine, Qt::RoundCap));
  p.setBrush(Qt::NoBrush);
  p.drawArc(QRectF(4, 4, 16, 16), 30 * 16, 290 * 16);
  QPainterPath head2;
  head2.moveTo(19.5, 3.5);
  head2.lineTo(19.5, 9.5);
  head2.lineTo(13.5, 8.5);
  p.setBrush(ink);
  p.setPen(Qt::NoPen);
  p.drawPath(head2);
  p.drawEllipse(QPointF(12, 12), 2.2, 2.2);
}

void drawStraight(QPainter& p, const QColor& ink, const QPalette& /*palette*/) {
  drawScalp(p, ink);
  QPainterPath path(QPointF(9, 5));
  path.cubicTo(QPointF(16, 4), QPointF(20, 10), QPointF(20, 22));
  p.setPen(QPen(QColor(0, 170, 220), 2.4, Qt::SolidLine, Qt::RoundCap));
  p.setBrush(Qt::NoBrush);
  p.drawPath(path);
  p.setBrush(QColor(0, 170, 220));
  p.drawEllipse(QPointF(9, 5), 1.6, 1.6);
}

void drawPonytail(QPainter& p, const QColor& ink, const QPalette& /*palette*/) {
  drawScalp(p, ink);
  const QColor magenta(220, 30, 170);
  p.setPen(QPen(magenta, 1.8));
  p.setBrush(Qt::NoBrush);
  p.drawEllipse(QRectF(10, 3, 8, 5));
  QPainterPath tail(QPointF(16, 6));
  tail.cubicTo(QPointF(22, 9), QPointF(21, 16), QPointF(19, 22));
  p.setPen(QPen(magenta, 2.4, Qt::SolidLine, Qt::RoundCap));
  p.drawPath(tail);
}

void drawCurl(QPainter& p, const QColor& ink, const QPalette& /*palette*/) {
  drawScalp(p, ink);
  QPainterPath wave(QPointF(12, 5));
  for (int i = 1; i <= 34; ++i) {
    const double t = i / 34.0;
    wave.lineTo(QPointF(17 + 3.5 * std::sin(t * 3.0 * 2.0 * std::numbers::pi) * t, 5 + 17 * t));
  }
  p.setPen(QPen(QColor(215, 160, 0), 2.0, Qt::SolidLine, Qt::RoundCap));
  p.setBrush(Qt::NoBrush);
  p.drawPath(wave);
}

void drawProbe(QPainter& p, const QColor& ink, const QPalette& /*palette*/) {
  p.setPen(QPen(ink, 1.6));
  p.setBrush(Qt::NoBrush);
  p.drawEllipse(QPointF(11, 13), 6, 6);
  p.drawLine(QPointF(11, 4), QPointF(11, 9));
  p.drawLine(QPointF(11, 17), QPointF(11, 22));
  p.drawLine(QPointF(2, 13), QPointF(7, 13));
  p.drawLine(QPointF(15, 13), QPointF(20, 13));
  p.setPen(QPen(QColor(40, 120, 230), 2.2, Qt::SolidLine, Qt::RoundCap));
  p.drawLine(QPointF(11, 13), QPointF(20, 4));
  QPainterPath arrow;
  arrow.moveTo(22, 2);
  arrow.lineTo(16, 4);
  arrow.lineTo(20, 8);
  arrow.closeSubpath();
  p.setBrush(QColor(40, 120, 230));
  p.setPen(Qt::NoPen);
  p.drawPath(arrow);
}

void drawPick(QPainter& p, const QColor& ink, const QPalette& palette) {
  QPainterPath strand(QPointF(4, 2));
  strand.cubicTo(QPointF(4, 10), QPointF(10, 12), QPointF(8, 22));
  p.setPen(QPen(QColor(120, 70, 30), 2.0, Qt::SolidLine, Qt::RoundCap));
  p.setBrush(Qt::NoBrush);
  p.drawPath(strand);
  QPainterPath cursor;
  cursor.moveTo(11, 6);
  cursor.lineTo(11, 21);
  cursor.lineTo(14.5, 17.5);
  cursor.lineTo(17, 22.5);
  cursor.lineTo(19, 21.5);
  cursor.lineTo(16.5, 16.5);
  cursor.lineTo(21, 16.5);
  cursor.closeSubpath();
  p.setPen(QPen(ink, 1.2));
  p.setBrush(palette.color(QPalette::Base));
  p.drawPath(cursor);
}

void drawLasso(QPainter& p, const QColor& /*ink*/, const QPalette& /*palette*/) {
  p.setPen(QPen(QColor(255, 140, 0), 1.8, Qt::DashLine, Qt::RoundCap));
  p.setBrush(Qt::NoBrush);
  p.drawEllipse(QRectF(3, 3, 18, 13));
  QPainterPath tail(QPointF(8, 15));
  tail.cubicTo(QPointF(6, 19), QPointF(10, 20), QPointF(9, 23));
  p.setPen(QPen(QColor(255, 140, 0), 1.8, Qt::SolidLine, Qt::RoundCap));
  p.drawPath(tail);
}

void drawCut(QPainter& p, const QColor& /*ink*/, const QPalette& /*palette*/) {
  p.setPen(QPen(QColor(120, 70, 30), 1.6, Qt::SolidLine, Qt::RoundCap));
  for (const double x : {7.0, 12.0, 17.0}) p.drawLine(QPointF(x, 2), QPointF(x, 12));
  p.setPen(QPen(QColor(120, 70, 30, 90), 1.6, Qt::DotLine, Qt::RoundCap));
  for (const double x : {7.0, 12.0, 17.0}) p.drawLine(QPointF(x, 15), QPointF(x, 22));
  p.setPen(QPen(QColor(220, 40, 40), 2.4, Qt::SolidLine, Qt::RoundCap));
  p.drawLine(QPointF(2, 13.5), QPointF(22, 13.5));
}

void drawCurlEdit(QPainter& p, const QColor& /*ink*/, const QPalette& /*palette*/) {
  for (const double x0 : {7.0, 15.0}) {
    QPainterPath wave(QPointF(x0, 2));
    for (int i = 1; i <= 30; ++i) {
      const double t = i / 30.0;
      wave.lineTo(QPointF(x0 + 3.0 * std::sin(t * 3.0 * 2.0 * std::numbers::pi) * t, 2 + 20 * t));
    }
    p.setPen(QPen(QColor(120, 70, 30), 1.6, Qt::SolidLine, Qt::RoundCap));
    p.setBrush(Qt::NoBrush);
    p.drawPath(wave);
  }
  p.setPen(QPen(QColor(255, 140, 0), 1.4));
  p.drawRect(QRectF(2.5, 1.5, 19, 21));
}

void drawDrag(QPainter& p, const QColor& /*ink*/, const QPalette& /*palette*/) {
  QPainterPath strand(QPointF(6, 2));
  strand.cubicTo(QPointF(6, 10), QPointF(12, 14), QPointF(18, 20));
  p.setPen(QPen(QColor(120, 70, 30), 2.0, Qt::SolidLine, Qt::RoundCap));
  p.setBrush(Qt::NoBrush);
  p.drawPath(strand);
  p.setPen(QPen(QColor(40, 120, 230), 2.0, Qt::SolidLine, Qt::RoundCap));
  p.drawLine(QPointF(9, 11), QPointF(20, 7));
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(40, 120, 230));
  p.drawEllipse(QPointF(9, 11), 2.2, 2.2);
  QPainterPath arrow;
  arrow.moveTo(22, 6);
  arrow.lineTo(17, 4.5);
  arrow.lineTo(18.5, 9.5);
  arrow.closeSubpath();
  p.drawPath(arrow);
}

void drawRegenerate(QPainter& p, const QColor& ink, const QPalette& /*palette*/) {
  drawScalp(p, ink);
  p.setPen(QPen(QColor(0, 170, 220), 2.4, Qt::SolidLine, Qt::RoundCap));
  p.drawLine(QPointF(12, 5), QPointF(19, 22));
  p.setPen(QPen(QColor(255, 140, 0), 1.6));
  p.setBrush(Qt::NoBrush);
  p.drawArc(QRectF(1, 12, 10, 10), 30 * 16, 270 * 16);
}

using ToolPainter = void (*)(QPainter&, const QColor&, const QPalette&);

ToolPainter toolPainter(Tool tool) {
  switch (tool) {
    case Tool::Navigate:
      return drawNavigate;
    case Tool::Straight:
      return drawStraight;
    case Tool::Ponytail:
      return drawPonytail;
    case Tool::Curl:
      return drawCurl;
    case Tool::Probe:
      return drawProbe;
    case Tool::Pick:
      return drawPick;
    case Tool::Lasso:
      return drawLasso;
    case Tool::Cut:
      return drawCut;
    case Tool::CurlEdit:
      return drawCurlEdit;
    case Tool::Drag:
      return drawDrag;
    case Tool::Regenerate:
      return drawRegenerate;
  }
  return nullptr;
}

}  // namespace

QIcon toolIcon(Tool tool, const QPalette& palette) {
  const ToolPainter draw = toolPainter(tool);
  if (draw == nullptr) return {};
  const QColor ink = palette.color(QPalette::WindowText);
  return paintedIcon([&](QPainter& p) { draw(p, ink, palette); });
}

QIcon viewIcon(const QString& view, const QPalette& palette) {
  const QColor ink = palette.color(QPalette::WindowText);
  return paintedIcon([&](QPainter& p) {
    // A small cube with the face the camera looks at filled.
    const QPointF f[4] = {{4, 9}, {15, 9}, {15, 20}, {4, 20}};
    const QPointF t[4] = {{4, 9}, {9, 4}, {20, 4}, {15, 9}};
    const QPointF s[4] = {{15, 9}, {20, 4}, {20, 15}, {15, 20}};
    const QColor lit(70, 140, 230);
    const QColor dim = palette.color(QPalette::Base);
    p.setPen(QPen(ink, 1.2));
    p.setBrush(view == "front" || view == "back" ? lit : dim);
    p.drawPolygon(f, 4);
    p.setBrush(view == "top" ? lit : dim);
    p.drawPolygon(t, 4);
    p.setBrush(view == "side" ? lit : dim);
    p.drawPolygon(s, 4);
    if (view == "back") {
      p.setPen(QPen(palette.color(QPalette::Base), 1.6));
      p.drawLine(QPointF(6.5, 11.5), QPointF(12.5, 17.5));
      p.drawLine(QPointF(12.5, 11.5), QPointF(6.5, 17.5));
    }
    if (view == "reset") {
      p.setPen(QPen(lit, 1.8));
      p.setBrush(Qt::NoBrush);
      p.drawRect(QRectF(1.5, 1.5, 21, 21));
    }
  });
}

QString toolHint(Tool tool) {
  switch (tool) {
    case Tool::Navigate:
      return tr(
          "Navigate: drag to rotate, right-drag or wheel to zoom, middle-drag to pan");
    case Tool::Straight:
      return tr(
          "Straight curve: drag from the scalp in the direction the hair should fall");
    case Tool::Ponytail:
      return tr("Ponytail: draw a circle on the scalp, then drag its tail");
    case Tool::Curl:
      return tr("Curl curve: draw a wavy stroke starting on the scalp");
    case Tool::Probe:
      return tr("Probe: click to read the vector field");
    case Tool::Pick:
      return tr(
          "Pick: click a strand to inspect it and select its wisp (Shift adds, Ctrl toggles)");
    case Tool::Lasso:
      return tr(
          "Lasso: drag around wisps to select them (Shift adds, Ctrl removes)");
    case Tool::Cut:
      return tr("Cut: draw a stroke across the selected wisps to shorten them");
    case Tool::CurlEdit:
      return tr("Curl edit: draw a wavy stroke along the selected wisps to curl them");
    case Tool::Drag:
      return tr("Drag: grab a node of a selected master and move it");
    case Tool::Regenerate:
      return tr(
          "Re-generate: drag a straight stroke from the scalp to regrow the selected wisps");
  }
  return {};
}

}  // namespace hf::app
