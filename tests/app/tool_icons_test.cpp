// SPDX-License-Identifier: GPL-3.0-or-later
// The drawn tool and view icons and the tool hints (no display needed).
#include <QApplication>
#include <QImage>
#include <QPalette>
#include <QPixmap>
#include <QSet>
#include <QTest>
#include <vector>

#include "app/app_test.h"
#include "hf/widgets/hair_viewport.h"
#include "tool_icons.h"

namespace {

using hf::widgets::Tool;

const std::vector<Tool> kTools = {Tool::Navigate, Tool::Straight, Tool::Ponytail, Tool::Curl,
                                  Tool::Probe,    Tool::Pick,     Tool::Lasso,    Tool::Cut,
                                  Tool::CurlEdit, Tool::Drag,     Tool::Regenerate};

QImage imageOf(const QIcon& icon) { return icon.pixmap(48, 48).toImage(); }

/// Pixels that are not fully transparent.
int inkedPixels(const QImage& image) {
  int count = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) count += qAlpha(image.pixel(x, y)) > 0 ? 1 : 0;
  }
  return count;
}

class ToolIconsTest : public QObject {
  Q_OBJECT

 private slots:
  void everyToolHasItsOwnDrawnIcon();
  void iconsFollowThePalette();
  void viewIconsDifferByFace();
  void everyToolHasItsOwnHint();
};

void ToolIconsTest::everyToolHasItsOwnDrawnIcon() {
  const QPalette palette = QApplication::palette();
  std::vector<QImage> images;
  for (const Tool tool : kTools) {
    const QIcon icon = hf::app::toolIcon(tool, palette);
    QVERIFY(!icon.isNull());
    QCOMPARE(icon.availableSizes().front(), QSize(48, 48));
    const QImage image = imageOf(icon);
    QVERIFY2(inkedPixels(image) > 48, qPrintable(QString::number(static_cast<int>(tool))));
    QVERIFY(inkedPixels(image) < 48 * 48);  // a transparent background
    for (const QImage& other : images) QVERIFY(image != other);
    images.push_back(image);
  }
}

void ToolIconsTest::iconsFollowThePalette() {
  QPalette dark = QApplication::palette();
  dark.setColor(QPalette::WindowText, Qt::white);
  QPalette light = QApplication::palette();
  light.setColor(QPalette::WindowText, Qt::black);
  // The navigate icon is drawn in the text colour only; the cut icon in fixed colours.
  QVERIFY(imageOf(hf::app::toolIcon(Tool::Navigate, dark)) !=
          imageOf(hf::app::toolIcon(Tool::Navigate, light)));
  QCOMPARE(imageOf(hf::app::toolIcon(Tool::Cut, dark)),
           imageOf(hf::app::toolIcon(Tool::Cut, light)));
}

void ToolIconsTest::viewIconsDifferByFace() {
  const QPalette palette = QApplication::palette();
  std::vector<QImage> images;
  for (const char* view : {"front", "side", "back", "top", "reset"}) {
    const QImage image = imageOf(hf::app::viewIcon(QString::fromLatin1(view), palette));
    QVERIFY(inkedPixels(image) > 48);
    for (const QImage& other : images) QVERIFY(image != other);
    images.push_back(image);
  }
}

void ToolIconsTest::everyToolHasItsOwnHint() {
  QSet<QString> hints;
  for (const Tool tool : kTools) {
    const QString hint = hf::app::toolHint(tool);
    QVERIFY(!hint.isEmpty());
    hints.insert(hint);
  }
  QCOMPARE(hints.size(), static_cast<int>(kTools.size()));
  QVERIFY(hf::app::toolHint(Tool::Cut).startsWith("Cut: draw a stroke across the selected wisps"));
}

}  // namespace

HF_APP_TEST(ToolIconsTest);

#include "tool_icons_test.moc"
