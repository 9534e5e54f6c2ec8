// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QString>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "hf/document/hairstyle_document.h"

namespace hf::app {

class DocumentCommand;
class DocumentSession;
struct ShownResult;

// === What the user asked for, as document changes

/// \brief Turns the user's intents (a sketched stroke, a wisp edit drawn on the selection, a
/// parameter edit, a curve or edit deleted, enabled or moved) into commands on the session's
/// undo stack, refusing those core cannot turn into a change with core's reason.
///
/// A wisp edit stays pending until a result of its document arrives (`resultShown`): when
/// core reports that it did not apply, its command is undone and dropped from the event loop,
/// so the hairstyle is as it was. The command is only touched while it is alive and still the
/// newest on the stack.
class EditIntents : public QObject {
  Q_OBJECT

 public:
  /// \brief Intents on `session`'s document, checked against `shown` (the result on screen).
  EditIntents(DocumentSession& session, const ShownResult& shown, QObject* parent = nullptr);
  ~EditIntents() override;

  /// \brief Why a finished sketch stroke is refused (core's checkStroke / checkCircleStroke on
  /// the head on screen and the document's grid), or empty.
  QString strokeRefusal(CurveType type, bool circle, const Stroke& stroke) const;

  /// \brief A sketched curve (with the ponytail's circle).
  void addCurve(CurveType type, const Stroke& stroke, const std::optional<Stroke>& circle);
  /// \brief A cut or curl edit stroke on the wisps `selection`.
  void addEdit(EditType type, const Stroke& stroke, const std::vector<std::int32_t>& selection);
  /// \brief A re-generate stroke on the wisps `selection`.
  void addRegenerate(const Stroke& stroke, const std::vector<std::int32_t>& selection);
  /// \brief A finished drag of node `node` of master `wisp`, with the wisps `selection`.
  void addDrag(std::int32_t wisp, std::int32_t node, const Eigen::Vector3d& translation,
               const std::vector<std::int32_t>& selection);
  /// \brief A document from the parameters panel (a merging command).
  void editParameters(HairstyleDocument edited);
  /// \brief Deletes curve `index` (ignored when out of range).
  void removeCurve(int index);
  /// \brief Enables or disables edit `index` (ignored when out of range or unchanged).
  void setEditEnabled(int index, bool enabled);
  /// \brief Removes edit `index` (ignored when out of range).
  void removeEdit(int index);
  /// \brief Moves edit `index` to `newIndex` (ignored when either is out of range or equal).
  void moveEdit(int index, int newIndex);

  /// \brief A result of `document` is on screen: settles the pending wisp edit.
  void resultShown(const HairstyleDocument& document);
  /// \brief Whether a wisp edit waits for the result of its document.
  bool editPending() const noexcept { return pending_ != nullptr; }

  /// \brief "#2 straight": curve `index` of the document, for messages.
  QString curveName(int index) const;

 signals:
  /// \brief An intent was refused; `message` says why (status bar).
  void refused(const QString& message);
  /// \brief An intent became a command (the last refusal no longer applies).
  void accepted();
  /// \brief A passing message for the status bar.
  void status(const QString& message, int milliseconds);

 private:
  struct Pending;

  /// Refused with core's reason when core cannot turn `curve` into a curve on the head on
  /// screen; `prefix` starts the message.
  bool refuseGeometry(const HairCurve& curve, const QString& prefix);
  void pushEdit(WispEdit edit, const QString& text);
  void undoUnapplied(const std::shared_ptr<Pending>& pending, const QString& message);

  DocumentSession& session_;
  const ShownResult& shown_;
  std::shared_ptr<Pending> pending_;
};

}  // namespace hf::app
