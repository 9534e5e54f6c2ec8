// SPDX-License-Identifier: GPL-3.0-or-later
// The document session alone (no window, no display): open, save, undo, the head, exports and
// the recent-files list.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include "app/app_test.h"
#include "document_session.h"
#include "hf/io/document_io.h"

namespace {

class DocumentSessionTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void init();
  void openInstallsTheDocumentWithACleanHistory();
  void failedOpenKeepsTheDocument();
  void changesAreUndoableAndMarkTheDocumentModified();
  void saveAsRebasesAndMarksClean();
  void headThatFailsToLoadLeavesTheHistoryAlone();
  void newDocumentDropsTheHistory();
  void exportWithoutAResultIsRefused();
  void recentFilesKeepTheNewestFirst();

 private:
  QString copyOfExample(const QString& name) const;

  QTemporaryDir folder_;
  QString example_;
};

void DocumentSessionTest::initTestCase() {
  QVERIFY(folder_.isValid());
  example_ = QDir(QStringLiteral(HF_TEST_DATA_DIR)).filePath("styles/fig10_straight.json");
  QVERIFY(QFileInfo::exists(example_));
}

void DocumentSessionTest::init() { QSettings().remove("recentFiles"); }

QString DocumentSessionTest::copyOfExample(const QString& name) const {
  const QString path = QDir(folder_.path()).filePath(name);
  QFile::remove(path);
  return QFile::copy(example_, path) ? path : QString();
}

void DocumentSessionTest::openInstallsTheDocumentWithACleanHistory() {
  hf::app::DocumentSession session;
  QSignalSpy installed(&session, &hf::app::DocumentSession::documentInstalled);
  QSignalSpy replacing(&session, &hf::app::DocumentSession::documentReplacing);
  QVERIFY(session.untitled());
  QVERIFY(session.openDocument(example_));
  const auto expected = hf::readDocument(example_.toStdString());
  QVERIFY(expected.has_value());
  QCOMPARE(session.document() == *expected, true);
  QCOMPARE(session.path(), QFileInfo(example_).absoluteFilePath());
  QCOMPARE(QString::fromStdString(session.baseDir().string()),
           QFileInfo(example_).absolutePath());
  QCOMPARE(installed.count(), 1);
  QCOMPARE(replacing.count(), 1);
  QVERIFY(session.undoStack()->isClean());
  QCOMPARE(session.undoStack()->count(), 0);
}

void DocumentSessionTest::failedOpenKeepsTheDocument() {
  hf::app::DocumentSession session;
  QVERIFY(session.openDocument(example_));
  const hf::HairstyleDocument before = session.document();
  QSignalSpy fileError(&session, &hf::app::DocumentSession::fileError);
  QSignalSpy installed(&session, &hf::app::DocumentSession::documentInstalled);
  const QString missing = QDir(folder_.path()).filePath("missing.json");
  QVERIFY(!session.openDocument(missing));
  QCOMPARE(fileError.count(), 1);
  QVERIFY2(fileError.front().at(1).toString().contains("missing.json"),
           qPrintable(fileError.front().at(1).toString()));
  QCOMPARE(installed.count(), 0);
  QCOMPARE(session.document() == before, true);
  QCOMPARE(session.path(), QFileInfo(example_).absoluteFilePath());
}

void DocumentSessionTest::changesAreUndoableAndMarkTheDocumentModified() {
  hf::app::DocumentSession session;
  QVERIFY(session.openDocument(example_));
  const hf::HairstyleDocument original = session.document();
  QSignalSpy installed(&session, &hf::app::DocumentSession::documentInstalled);
  hf::HairstyleDocument seeded = original;
  seeded.seed = 7;
  session.push(seeded, "Seed");
  hf::HairstyleDocument counted = seeded;
  counted.wisps.count = 17;
  session.pushParameterEdit(counted);
  QCOMPARE(installed.count(), 2);
  QCOMPARE(session.undoStack()->count(), 2);
  QCOMPARE(session.undoStack()->undoText(), QStringLiteral("Set wisps.count"));
  QVERIFY(!session.undoStack()->isClean());
  session.undoStack()->undo();
  QCOMPARE(session.document() == seeded, true);
  session.undoStack()->undo();
  QCOMPARE(session.document() == original, true);
  QVERIFY(session.undoStack()->isClean());
  session.undoStack()->redo();
  QCOMPARE(session.document().seed, std::uint64_t{7});
  QCOMPARE(installed.count(), 5);
}

void DocumentSessionTest::saveAsRebasesAndMarksClean() {
  const QString source = copyOfExample("source.json");
  QVERIFY(!source.isEmpty());
  hf::app::DocumentSession session;
  QVERIFY(session.openDocument(source));
  hf::HairstyleDocument changed = session.document();
  changed.seed = 11;
  session.push(changed, "Seed");
  QVERIFY(QDir(folder_.path()).mkpath("elsewhere"));
  const QString target = QDir(folder_.path()).filePath("elsewhere/saved.json");
  QSignalSpy rebased(&session, &hf::app::DocumentSession::documentRebased);
  QSignalSpy installed(&session, &hf::app::DocumentSession::documentInstalled);
  QVERIFY(session.saveAs(target));
  QCOMPARE(rebased.count(), 1);
  QCOMPARE(installed.count(), 0);  // the same document: nothing to regenerate
  QVERIFY(session.undoStack()->isClean());
  QCOMPARE(session.path(), QFileInfo(target).absoluteFilePath());
  QCOMPARE(QString::fromStdString(session.baseDir().string()), QFileInfo(target).absolutePath());
  const auto reread = hf::readDocument(target.toStdString());
  QVERIFY(reread.has_value());
  QCOMPARE(*reread == session.document(), true);
  QCOMPARE(reread->seed, std::uint64_t{11});
}

void DocumentSessionTest::headThatFailsToLoadLeavesTheHistoryAlone() {
  hf::app::DocumentSession session;
  QVERIFY(session.openDocument(example_));
  const hf::HairstyleDocument before = session.document();
  const QString broken = QDir(folder_.path()).filePath("no-such-head.obj");
  QSignalSpy error(&session, &hf::app::DocumentSession::error);
  QSignalSpy headChanged(&session, &hf::app::DocumentSession::headChanged);
  QVERIFY(!session.setHeadMesh(broken));
  QCOMPARE(error.count(), 1);
  QVERIFY2(error.front().front().toString().startsWith("Open head: "),
           qPrintable(error.front().front().toString()));
  QCOMPARE(headChanged.count(), 0);
  QCOMPARE(session.document() == before, true);
  QCOMPARE(session.undoStack()->count(), 0);
  QVERIFY(session.undoStack()->isClean());
}

void DocumentSessionTest::newDocumentDropsTheHistory() {
  hf::app::DocumentSession session;
  QVERIFY(session.openDocument(example_));
  hf::HairstyleDocument changed = session.document();
  changed.seed = 3;
  session.push(changed, "Seed");
  QSignalSpy pathChanged(&session, &hf::app::DocumentSession::pathChanged);
  session.newDocument();
  QCOMPARE(session.document() == hf::HairstyleDocument{}, true);
  QVERIFY(session.untitled());
  QCOMPARE(session.dialogFolder(), QString());
  QCOMPARE(session.undoStack()->count(), 0);
  QVERIFY(session.undoStack()->isClean());
  QCOMPARE(pathChanged.count(), 1);
}

void DocumentSessionTest::exportWithoutAResultIsRefused() {
  hf::app::DocumentSession session;
  QSignalSpy error(&session, &hf::app::DocumentSession::error);
  const QString path = QDir(folder_.path()).filePath("none.vtp");
  QVERIFY(!session.exportStrands(nullptr, path));
  QVERIFY(!session.exportField(nullptr, QDir(folder_.path()).filePath("none.vti")));
  QCOMPARE(error.count(), 2);
  QCOMPARE(error.at(0).front().toString(),
           QStringLiteral("Nothing to export yet: no hairstyle has been generated"));
  QCOMPARE(error.at(1).front().toString(),
           QStringLiteral("Nothing to export yet: no field has been computed"));
  QVERIFY(!QFileInfo::exists(path));
}

void DocumentSessionTest::recentFilesKeepTheNewestFirst() {
  hf::app::DocumentSession session;
  QSignalSpy changed(&session, &hf::app::DocumentSession::recentFilesChanged);
  QStringList opened;
  for (int i = 0; i < hf::app::DocumentSession::kMaxRecentFiles + 2; ++i) {
    const QString path = copyOfExample(QStringLiteral("recent%1.json").arg(i));
    QVERIFY(session.openDocument(path));
    opened.prepend(QFileInfo(path).absoluteFilePath());
  }
  QVERIFY(session.openDocument(opened.at(3)));  // an old one moves to the front, once
  QStringList expected = opened;
  expected.move(3, 0);
  expected = expected.mid(0, hf::app::DocumentSession::kMaxRecentFiles);
  QCOMPARE(session.recentFiles(), expected);
  QCOMPARE(changed.count(), hf::app::DocumentSession::kMaxRecentFiles + 3);
  session.clearRecentFiles();
  QVERIFY(session.recentFiles().isEmpty());
}

}  // namespace

HF_APP_TEST(DocumentSessionTest);

#include "document_session_test.moc"
