// SPDX-License-Identifier: GPL-3.0-or-later
// The About box (no display needed).
#include <QDialog>
#include <QDialogButtonBox>
#include <QPushButton>
#include <QTest>
#include <QTextBrowser>
#include <memory>

#include "about_dialog.h"
#include "app/app_test.h"

namespace {

class AboutDialogTest : public QObject {
  Q_OBJECT

 private slots:
  void textNamesThePaperTheLicenceAndTheHeads();
  void closeButtonRejects();
};

void AboutDialogTest::textNamesThePaperTheLicenceAndTheHeads() {
  std::unique_ptr<QDialog> dialog(hf::app::makeAboutDialog(nullptr));
  QCOMPARE(dialog->windowTitle(), QStringLiteral("About HairFlow"));
  const auto* browser = dialog->findChild<QTextBrowser*>();
  QVERIFY(browser);
  QVERIFY(browser->openExternalLinks());
  const QString text = browser->toPlainText();
  QVERIFY2(text.startsWith("HairFlow "), qPrintable(text.left(40)));
  QVERIFY(text.contains("Wang B, Sun ZX, Zhang Y"));
  QVERIFY(text.contains("GPL-3.0-or-later"));
  QVERIFY(text.contains("Lee Perry-Smith"));
  QVERIFY(text.contains("Advanced Micro Devices"));
  QVERIFY(text.contains(QStringLiteral("Qt %1").arg(QString::fromLatin1(qVersion()))));
  QVERIFY(hf::app::aboutHtml().startsWith("<h2>HairFlow "));
}

void AboutDialogTest::closeButtonRejects() {
  std::unique_ptr<QDialog> dialog(hf::app::makeAboutDialog(nullptr));
  auto* buttons = dialog->findChild<QDialogButtonBox*>();
  QVERIFY(buttons);
  QPushButton* close = buttons->button(QDialogButtonBox::Close);
  QVERIFY(close);
  dialog->show();
  close->click();
  QCOMPARE(dialog->result(), static_cast<int>(QDialog::Rejected));
  QVERIFY(!dialog->isVisible());
}

}  // namespace

HF_APP_TEST(AboutDialogTest);

#include "about_dialog_test.moc"
