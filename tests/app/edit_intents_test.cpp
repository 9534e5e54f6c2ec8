// SPDX-License-Identifier: GPL-3.0-or-later
// Stroke and edit intents alone (no window, no display): what becomes a command, what is
// refused, and the pending wisp edit that is undone when its run reports it not applied.
#include <QCoreApplication>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>
#include <memory>
#include <vector>

#include "app/app_test.h"
#include "document_session.h"
#include "edit_intents.h"
#include "result_presenter.h"

namespace {

/// A stroke of `count` points, `step` pixels apart, downwards from (100, 50).
hf::Stroke downStroke(int count, double step) {
  hf::Stroke stroke;
  for (int i = 0; i < count; ++i) stroke.points.emplace_back(100.0, 50.0 + step * i);
  return stroke;
}

/// A result whose only edit report says `applied` (and why not).
std::shared_ptr<const hf::PipelineResult> resultWithReport(bool applied) {
  auto result = std::make_shared<hf::PipelineResult>();
  hf::EditReport report;
  report.applied = applied;
  report.message = applied ? "" : "edits[0]: the stroke crosses none of the selected masters";
  result->editReports = std::make_shared<const std::vector<hf::EditReport>>(1, report);
  return result;
}

class EditIntentsTest : public QObject {
  Q_OBJECT

 private slots:
  void shortStrokeWithoutAHeadIsRefused();
  void curveStrokeBecomesAnUndoableCommand();
  void editWithoutASelectionIsRefused();
  void unappliedEditIsUndoneFromTheEventLoop();
  void appliedEditStays();
  void editOfAnOlderDocumentStaysPending();
  void deletedEditCommandIsNotTouched();
  void editListChangesAreCommands();
};

void EditIntentsTest::shortStrokeWithoutAHeadIsRefused() {
  hf::app::DocumentSession session;
  hf::app::ShownResult shown;
  hf::app::EditIntents intents(session, shown);
  const QString refusal = intents.strokeRefusal(hf::CurveType::Straight, false, downStroke(2, 2.0));
  QVERIFY2(refusal.startsWith("Stroke not added: straight stroke: 2 px long, draw at least 8 px"),
           qPrintable(refusal));
  QCOMPARE(intents.strokeRefusal(hf::CurveType::Straight, false, downStroke(10, 5.0)), QString());
  QSignalSpy refused(&intents, &hf::app::EditIntents::refused);
  intents.addCurve(hf::CurveType::Straight, downStroke(2, 2.0), std::nullopt);
  QCOMPARE(refused.count(), 1);
  QCOMPARE(session.undoStack()->count(), 0);
}

void EditIntentsTest::curveStrokeBecomesAnUndoableCommand() {
  hf::app::DocumentSession session;
  hf::app::ShownResult shown;
  hf::app::EditIntents intents(session, shown);
  QSignalSpy accepted(&intents, &hf::app::EditIntents::accepted);
  intents.addCurve(hf::CurveType::Curl, downStroke(10, 5.0), std::nullopt);
  QCOMPARE(accepted.count(), 1);
  QCOMPARE(session.document().curves.size(), std::size_t{1});
  QCOMPARE(session.document().curves[0].type, hf::CurveType::Curl);
  QCOMPARE(session.undoStack()->undoText(), QStringLiteral("Add curl curve"));
  QCOMPARE(intents.curveName(0), QStringLiteral("#0 curl"));
  QCOMPARE(intents.curveName(4), QStringLiteral("#4"));
  intents.removeCurve(0);
  QVERIFY(session.document().curves.empty());
  QCOMPARE(session.undoStack()->undoText(), QStringLiteral("Delete curve #0 curl"));
  intents.removeCurve(0);  // out of range: nothing
  QCOMPARE(session.undoStack()->count(), 2);
  session.undoStack()->undo();
  QCOMPARE(session.document().curves.size(), std::size_t{1});
}

void EditIntentsTest::editWithoutASelectionIsRefused() {
  hf::app::DocumentSession session;
  hf::app::ShownResult shown;
  hf::app::EditIntents intents(session, shown);
  QSignalSpy refused(&intents, &hf::app::EditIntents::refused);
  intents.addEdit(hf::EditType::Cut, downStroke(10, 5.0), {});
  QCOMPARE(refused.count(), 1);
  QCOMPARE(refused.front().front().toString(),
           QStringLiteral("Select wisps first (Pick or Lasso), then draw the cut edit"));
  QCOMPARE(session.undoStack()->count(), 0);
  QVERIFY(!intents.editPending());
}

void EditIntentsTest::unappliedEditIsUndoneFromTheEventLoop() {
  hf::app::DocumentSession session;
  hf::app::ShownResult shown;
  hf::app::EditIntents intents(session, shown);
  QSignalSpy status(&intents, &hf::app::EditIntents::status);
  intents.addEdit(hf::EditType::Cut, downStroke(10, 5.0), {0, 2});
  QVERIFY(intents.editPending());
  QCOMPARE(session.document().edits.size(), std::size_t{1});
  QCOMPARE(session.undoStack()->undoText(), QStringLiteral("Add cut edit"));
  shown.result = resultWithReport(false);
  shown.document = session.document();
  intents.resultShown(shown.document);
  QVERIFY(!intents.editPending());
  QCOMPARE(session.undoStack()->count(), 1);  // not from inside the runner's report
  QCoreApplication::processEvents();
  QVERIFY(session.document().edits.empty());
  QCOMPARE(session.undoStack()->count(), 0);  // dropped, not left to redo
  QCOMPARE(status.count(), 1);
  QVERIFY2(status.front().front().toString().startsWith("Edit not applied, undone: edits[0]"),
           qPrintable(status.front().front().toString()));
}

void EditIntentsTest::appliedEditStays() {
  hf::app::DocumentSession session;
  hf::app::ShownResult shown;
  hf::app::EditIntents intents(session, shown);
  intents.addEdit(hf::EditType::Curl, downStroke(10, 5.0), {1});
  shown.result = resultWithReport(true);
  shown.document = session.document();
  intents.resultShown(shown.document);
  QCoreApplication::processEvents();
  QVERIFY(!intents.editPending());
  QCOMPARE(session.document().edits.size(), std::size_t{1});
  QCOMPARE(session.undoStack()->count(), 1);
}

void EditIntentsTest::editOfAnOlderDocumentStaysPending() {
  hf::app::DocumentSession session;
  hf::app::ShownResult shown;
  hf::app::EditIntents intents(session, shown);
  const hf::HairstyleDocument before = session.document();
  intents.addEdit(hf::EditType::Cut, downStroke(10, 5.0), {1});
  shown.result = resultWithReport(false);
  shown.document = before;
  intents.resultShown(before);  // the run of the document before the edit reported first
  QVERIFY(intents.editPending());
  session.undoStack()->undo();  // the document moved on: the edit is no longer awaited
  intents.resultShown(before);
  QVERIFY(!intents.editPending());
  QCoreApplication::processEvents();
  QCOMPARE(session.undoStack()->count(), 1);
  QCOMPARE(session.undoStack()->index(), 0);
}

void EditIntentsTest::deletedEditCommandIsNotTouched() {
  // Issue 10: the window compared the edit's command pointer after the stack could have
  // deleted it; a new command at the same address would have been undone in its place.
  hf::app::DocumentSession session;
  hf::app::ShownResult shown;
  hf::app::EditIntents intents(session, shown);
  QSignalSpy status(&intents, &hf::app::EditIntents::status);
  const hf::HairstyleDocument original = session.document();
  intents.addEdit(hf::EditType::Cut, downStroke(10, 5.0), {0});
  const hf::HairstyleDocument edited = session.document();
  shown.result = resultWithReport(false);
  shown.document = edited;
  intents.resultShown(edited);  // the edit was not applied: its undo waits for the event loop
  // Before the undo runs, the user undoes the edit and makes another change (the edit's command
  // is deleted), undoes that too and adds the same edit again: the new edit's command is an
  // EditCommand of the same size, allocated just after the first one was freed, so the allocator
  // hands it the first one's address: glibc's does, and ASan's without its quarantine (CTest sets
  // ASAN_OPTIONS=quarantine_size_mb=0:thread_local_quarantine_size_kb=0 for this test).
  session.undoStack()->undo();
  hf::HairstyleDocument other = original;
  other.wisps.count += 1;
  session.push(other, "Another change");
  session.undoStack()->undo();
  intents.addEdit(hf::EditType::Cut, downStroke(10, 5.0), {0});
  QCOMPARE(session.document() == edited, true);
  QCOMPARE(session.undoStack()->count(), 1);
  QCoreApplication::processEvents();
  // The new edit is untouched: still on the stack, still the document, and no status message.
  QCOMPARE(session.undoStack()->count(), 1);
  QCOMPARE(session.undoStack()->index(), 1);
  QCOMPARE(session.document() == edited, true);
  QCOMPARE(status.count(), 0);
}

void EditIntentsTest::editListChangesAreCommands() {
  hf::app::DocumentSession session;
  hf::app::ShownResult shown;
  hf::app::EditIntents intents(session, shown);
  intents.addEdit(hf::EditType::Cut, downStroke(10, 5.0), {0});
  intents.addEdit(hf::EditType::Curl, downStroke(10, 5.0), {1});
  QCOMPARE(session.document().edits.size(), std::size_t{2});
  intents.setEditEnabled(0, false);
  QVERIFY(!session.document().edits[0].enabled);
  QCOMPARE(session.undoStack()->undoText(), QStringLiteral("Disable edit 0"));
  intents.setEditEnabled(0, false);  // unchanged: no command
  intents.moveEdit(0, 1);
  QCOMPARE(session.document().edits[0].type, hf::EditType::Curl);
  QCOMPARE(session.undoStack()->undoText(), QStringLiteral("Move edit 0"));
  intents.moveEdit(1, 1);
  intents.moveEdit(0, 5);
  intents.removeEdit(1);
  QCOMPARE(session.document().edits.size(), std::size_t{1});
  QCOMPARE(session.undoStack()->undoText(), QStringLiteral("Remove edit 1"));
  QCOMPARE(session.undoStack()->count(), 5);
}

}  // namespace

HF_APP_TEST(EditIntentsTest);

#include "edit_intents_test.moc"
