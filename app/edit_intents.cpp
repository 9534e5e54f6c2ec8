// SPDX-License-Identifier: GPL-3.0-or-later
#include "edit_intents.h"

#include <QCoreApplication>
#include <QTimer>
#include <QUndoStack>
#include <algorithm>
#include <cmath>
#include <exception>
#include <utility>

#include "commands.h"
#include "document_session.h"
#include "hf/constraints/curve_geometry.h"
#include "hf/strands/edits.h"
#include "result_presenter.h"

namespace hf::app {
namespace {

QString tr(const char* text) { return QCoreApplication::translate("hf::app::MainWindow", text); }

QString curveTypeLabel(CurveType type) {
  switch (type) {
    case CurveType::Straight:
      return tr("straight");
    case CurveType::Ponytail:
      return tr("ponytail");
    case CurveType::Curl:
      return tr("curl");
  }
  return {};
}

QString editLabel(EditType type) {
  switch (type) {
    case EditType::Cut:
      return tr("cut");
    case EditType::Curl:
      return tr("curl");
    case EditType::Drag:
      return tr("drag");
    case EditType::Regenerate:
      return tr("re-generate");
  }
  return {};
}

/// A wisp edit's command, with a token that expires when the stack deletes the command (an
/// undone command is deleted by the next push): whoever holds a `weak_ptr` to the token knows
/// whether the command still exists before comparing or touching it.
class EditCommand : public DocumentCommand {
 public:
  using DocumentCommand::DocumentCommand;
  std::weak_ptr<const char> token() const { return alive_; }

 private:
  std::shared_ptr<const char> alive_ = std::make_shared<const char>('\0');
};

}  // namespace

/// The newest wisp edit until a result of its document reports whether it applied.
struct EditIntents::Pending {
  HairstyleDocument document;
  DocumentCommand* command = nullptr;  ///< owned by the stack; only used while `alive`
  std::weak_ptr<const char> alive;
};

EditIntents::EditIntents(DocumentSession& session, const ShownResult& shown, QObject* parent)
    : QObject(parent), session_(session), shown_(shown) {}

EditIntents::~EditIntents() = default;

QString EditIntents::curveName(int index) const {
  const auto& curves = session_.document().curves;
  if (index < 0 || index >= static_cast<int>(curves.size()))
    return QStringLiteral("#%1").arg(index);
  return QStringLiteral("#%1 %2").arg(index).arg(
      curveTypeLabel(curves[static_cast<std::size_t>(index)].type));
}

// --- Curves

QString EditIntents::strokeRefusal(CurveType type, bool circle, const Stroke& stroke) const {
  try {
    const HairstyleDocument& document = session_.document();
    Expected<void> ok;
    if (shown_.headIsCurrent(document)) {
      ok = circle ? checkCircleStroke(stroke, *shown_.result->head)
                  : checkStroke(stroke, type, *shown_.result->head, document.grid);
    } else if (strokePixelLength(stroke) < kMinStrokePixels) {
      // No head to check against yet (its first run is pending): at least refuse a click.
      const QString name = circle ? tr("ponytail circle")
                                  : tr("%1 stroke").arg(QString::fromUtf8(curveTypeName(type)));
      return tr("Stroke not added: %1: %2 px long, draw at least %3 px")
          .arg(name)
          .arg(std::round(strokePixelLength(stroke) * 10.0) / 10.0)
          .arg(kMinStrokePixels);
    }
    if (ok) return {};
    return tr("Stroke not added: %1").arg(QString::fromStdString(ok.error().message));
  } catch (const std::exception& e) {
    return tr("Stroke not added: %1").arg(QString::fromUtf8(e.what()));
  }
}

bool EditIntents::refuseGeometry(const HairCurve& curve, const QString& prefix) {
  const HairstyleDocument& document = session_.document();
  if (!shown_.headIsCurrent(document)) return false;
  try {
    const auto geometry = buildCurveGeometry(curve, document.curves.size(), *shown_.result->head,
                                             document.field);
    if (geometry) return false;
    emit refused(prefix.arg(QString::fromStdString(geometry.error().message)));
  } catch (const std::exception& e) {
    emit refused(prefix.arg(QString::fromUtf8(e.what())));
  }
  return true;
}

void EditIntents::addCurve(CurveType type, const Stroke& stroke,
                           const std::optional<Stroke>& circle) {
  // The viewport checked both strokes when they ended; a stroke from elsewhere is checked here.
  for (const auto& [part, isCircle] :
       {std::pair{&stroke, false}, std::pair{circle ? &*circle : nullptr, true}}) {
    if (part == nullptr) continue;
    if (const QString refusal = strokeRefusal(type, isCircle, *part); !refusal.isEmpty()) {
      emit refused(refusal);
      return;
    }
  }
  HairCurve curve;
  curve.type = type;
  curve.stroke = stroke;
  if (type == CurveType::Ponytail) curve.circleStroke = circle;
  // Refuse a stroke core cannot turn into a curve (it misses the scalp, a curl with no waves)
  // here, with core's reason, instead of adding a curve that breaks every later run.
  if (refuseGeometry(curve, tr("Stroke not added: %1"))) return;
  emit accepted();
  session_.push(withCurveAdded(session_.document(), std::move(curve)),
                tr("Add %1 curve").arg(curveTypeLabel(type)));
}

void EditIntents::removeCurve(int index) {
  if (index < 0 || index >= static_cast<int>(session_.document().curves.size())) return;
  session_.push(withCurveRemoved(session_.document(), static_cast<std::size_t>(index)),
                tr("Delete curve %1").arg(curveName(index)));
}

void EditIntents::editParameters(HairstyleDocument edited) {
  const HairstyleDocument& document = session_.document();
  if (edited == document) return;
  // New regions: edits by index alone (older documents) first get their wisps' roots.
  if (edited.wisps.count != document.wisps.count && shown_.result && shown_.result->masters &&
      shown_.document == document) {
    edited.edits = withRoots(edited.edits, *shown_.result->masters);
  }
  session_.pushParameterEdit(edited);
}

// --- Wisp edits (§2.2)

void EditIntents::addEdit(EditType type, const Stroke& stroke,
                          const std::vector<std::int32_t>& selection) {
  try {
    WispEdit edit;
    edit.type = type;
    edit.wisps = selection;
    edit.stroke = stroke;
    pushEdit(std::move(edit), tr("Add %1 edit").arg(editLabel(type)));
  } catch (const std::exception& e) {
    emit refused(tr("Edit not added: %1").arg(QString::fromUtf8(e.what())));
  }
}

void EditIntents::addRegenerate(const Stroke& stroke, const std::vector<std::int32_t>& selection) {
  try {
    HairCurve curve;
    curve.type = CurveType::Straight;
    curve.stroke = stroke;
    if (const QString refusal = strokeRefusal(CurveType::Straight, false, stroke);
        !refusal.isEmpty()) {
      emit refused(tr("Re-generate not added: %1").arg(refusal));
      return;
    }
    // As for a sketched curve: a stroke core cannot turn into a curve is refused with its reason.
    if (refuseGeometry(curve, tr("Re-generate not added: %1"))) return;
    WispEdit edit;
    edit.type = EditType::Regenerate;
    edit.wisps = selection;
    edit.curves.push_back(std::move(curve));
    pushEdit(std::move(edit), tr("Add %1 edit").arg(editLabel(EditType::Regenerate)));
  } catch (const std::exception& e) {
    emit refused(tr("Re-generate not added: %1").arg(QString::fromUtf8(e.what())));
  }
}

void EditIntents::addDrag(std::int32_t wisp, std::int32_t node, const Eigen::Vector3d& translation,
                          const std::vector<std::int32_t>& selection) {
  try {
    WispEdit edit;
    if (shown_.result && shown_.result->masters) {
      // The edit the viewport previewed while dragging (the same core call on the same masters).
      edit = makeDragEdit(*shown_.result->masters, selection, wisp,
                          static_cast<std::size_t>(std::max(0, node)), translation);
    } else {
      edit.type = EditType::Drag;
      edit.wisps = selection;
      if (std::find(edit.wisps.begin(), edit.wisps.end(), wisp) == edit.wisps.end()) {
        edit.wisps.insert(std::lower_bound(edit.wisps.begin(), edit.wisps.end(), wisp), wisp);
      }
      edit.node = node;
      edit.translation = translation;
    }
    pushEdit(std::move(edit), tr("Add %1 edit").arg(editLabel(EditType::Drag)));
  } catch (const std::exception& e) {
    emit refused(tr("Drag not added: %1").arg(QString::fromUtf8(e.what())));
  }
}

void EditIntents::pushEdit(WispEdit edit, const QString& text) {
  if (edit.wisps.empty()) {
    emit refused(tr("Select wisps first (Pick or Lasso), then draw the %1 edit")
                     .arg(editLabel(edit.type)));
    return;
  }
  emit accepted();
  // Where the chosen hair is, so the edit keeps it when the regions change (issue 9): the roots of
  // the selected wisps in the hairstyle the selection was made on.
  if (edit.roots.empty() && shown_.result && shown_.result->masters) {
    auto roots = wispRoots(*shown_.result->masters, edit.wisps);
    if (roots.size() == edit.wisps.size()) edit.roots = std::move(roots);
  }
  HairstyleDocument after = withEditAdded(session_.document(), std::move(edit));
  auto* command = new EditCommand(session_.state(), {after, session_.baseDir()}, text,
                                  session_.installer());
  pending_ = std::make_shared<Pending>(Pending{std::move(after), command, command->token()});
  session_.undoStack()->push(command);
}

void EditIntents::setEditEnabled(int index, bool enabled) {
  const auto& edits = session_.document().edits;
  if (index < 0 || index >= static_cast<int>(edits.size())) return;
  const auto i = static_cast<std::size_t>(index);
  if (edits[i].enabled == enabled) return;
  session_.push(withEditEnabled(session_.document(), i, enabled),
                (enabled ? tr("Enable edit %1") : tr("Disable edit %1")).arg(index));
}

void EditIntents::removeEdit(int index) {
  if (index < 0 || index >= static_cast<int>(session_.document().edits.size())) return;
  session_.push(withEditRemoved(session_.document(), static_cast<std::size_t>(index)),
                tr("Remove edit %1").arg(index));
}

void EditIntents::moveEdit(int index, int newIndex) {
  const int count = static_cast<int>(session_.document().edits.size());
  if (index < 0 || index >= count || newIndex < 0 || newIndex >= count || index == newIndex)
    return;
  session_.push(withEditMoved(session_.document(), static_cast<std::size_t>(index),
                              static_cast<std::size_t>(newIndex)),
                tr("Move edit %1").arg(index));
}

// --- The pending edit

void EditIntents::resultShown(const HairstyleDocument& document) {
  if (!pending_) return;
  if (document != pending_->document) {
    // The document moved on (another change, an undo) before the edit's run reported.
    if (session_.document() != pending_->document) pending_.reset();
    return;
  }
  const std::shared_ptr<Pending> pending = std::exchange(pending_, nullptr);
  const PipelineResult* result = shown_.result.get();
  const HairstyleDocument& edited = pending->document;
  if (result == nullptr || !result->editReports || edited.edits.empty()) return;
  const std::size_t index = edited.edits.size() - 1;
  if (index >= result->editReports->size()) return;
  const EditReport& report = (*result->editReports)[index];
  if (report.applied) return;
  // Undo it and drop it, so the hairstyle is as it was. Later, from the event loop: a document
  // submitted while the runner reports would wait for a run that never starts.
  const QString message = QString::fromStdString(report.message);
  QTimer::singleShot(0, this, [this, pending, message] { undoUnapplied(pending, message); });
}

void EditIntents::undoUnapplied(const std::shared_ptr<Pending>& pending, const QString& message) {
  try {
    // The command may be gone (undone, then dropped by a later push); only a live command that
    // is still the newest is compared and touched.
    QUndoStack* stack = session_.undoStack();
    const int top = stack->index() - 1;
    if (pending->alive.expired() || top < 0 || stack->command(top) != pending->command ||
        session_.document() != pending->document)
      return;
    pending->command->discardOnUndo();
    stack->undo();
    emit status(tr("Edit not applied, undone: %1").arg(message), 10000);
  } catch (const std::exception& e) {
    emit refused(tr("Could not undo the edit: %1").arg(QString::fromUtf8(e.what())));
  }
}

}  // namespace hf::app
