// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <memory>
#include <optional>
#include <string>

#include "hf/document/hairstyle_document.h"
#include "hf/expected.h"
#include "hf/fit/hairstyle_fit.h"
#include "hf/pipeline.h"
#include "hf/strands/strand_set.h"

namespace hf::app {

class DocumentSession;
struct ShownResult;

// === Reference strands and the fit to them (issue 11 §4)

/// \brief The reference strands read from a file (.hair, .obj, .vtp, .usda) and the fit of a
/// hairstyle document to them.
///
/// `open` reads a file and emits `referenceChanged` with the strands in metres (times `scale()`),
/// for the viewport's reference layer. `fit` runs `hf::fitHairstyle` on a worker thread, against
/// the head on screen and the edited document's settings; the fitted document replaces the
/// edited one as one undo step ("Fit Hairstyle to Reference"). When the result of that very
/// document arrives (`resultShown`), `hf::fitDistances` between the reference and the grown
/// hair is measured on a worker too and emitted as `distancesMeasured`. Nothing here shows a
/// dialog; no exception leaves it.
class ReferenceFit : public QObject {
  Q_OBJECT

 public:
  /// \brief No reference; fits change `session`'s document, checked against `shown`.
  ReferenceFit(DocumentSession& session, const ShownResult& shown, QObject* parent = nullptr);
  /// \brief Waits for a running fit or measurement (its result is dropped).
  ~ReferenceFit() override;

  /// \brief Reads the strands of `path` as the reference, at the scale its size suggests
  /// (`suggestedScale`). On failure the reference stays as it was and `fileError` carries the
  /// reader's one-line message.
  bool open(const QString& path);
  /// \brief Drops the reference.
  void clear();
  /// \brief Whether reference strands are loaded.
  bool loaded() const noexcept { return raw_ != nullptr; }
  /// \brief The reference file; empty when none.
  QString path() const { return path_; }
  /// \brief The strands as read (file units), or null.
  std::shared_ptr<const StrandSet> rawStrands() const { return raw_; }
  /// \brief The strands in metres (`rawStrands` times `scale`), or null; what the layer draws.
  std::shared_ptr<const StrandSet> strands() const { return scaled_; }
  /// \brief File units times this are metres (suggested on reading; the last fit's after a fit).
  double scale() const noexcept { return scale_; }
  /// \brief The largest extent of the raw strands' bounding box (file units), 0 when none.
  double rawExtent() const noexcept { return rawExtent_; }

  /// \brief Fits a document to the reference with `options` (guides, scale) on a worker. The
  /// reference is redrawn at `options.scale` at once.
  /// \returns false, with `error` emitted, when there is no reference, no head on screen for
  /// the edited document, or a fit is already running.
  bool fit(const FitOptions& options);
  /// \brief Whether a fit or a measurement runs.
  bool busy() const noexcept { return fitting_ || measuring_; }
  /// \brief A result of `document` is on screen: measures the distances when it is the fitted
  /// document's.
  void resultShown(const HairstyleDocument& document,
                   const std::shared_ptr<const PipelineResult>& result);
  /// \brief The distances measured after the last fit, if any.
  const std::optional<FitDistances>& distances() const noexcept { return distances_; }
  /// \brief The scale a reference `extent` file units across most likely means: 1 (metres) up
  /// to 3 units, 0.01 (centimetres) up to 300, else 0.001 (millimetres).
  static double suggestedScale(double extent);
  /// \brief "Fit: reference → hair 1.2 mm mean, 3.4 mm p90 · hair → reference ..." for `d`.
  static QString describe(const FitDistances& d);

 signals:
  /// \brief The reference changed: `strands` in metres, null when cleared.
  void referenceChanged(std::shared_ptr<const hf::StrandSet> strands);
  /// \brief A fit started on the worker.
  void fitStarted();
  /// \brief The fit replaced the document (`status` says how many guides from how many
  /// strands), or failed (`ok` false, `error` emitted).
  void fitFinished(bool ok);
  /// \brief The distances between the reference and the hair grown from the fitted document.
  void distancesMeasured(const hf::FitDistances& distances);
  /// \brief A one-line error for the status bar.
  void error(const QString& message);
  /// \brief A file could not be read (a title and its one-line message, for a box).
  void fileError(const QString& title, const QString& message);
  /// \brief A passing message for the status bar.
  void status(const QString& message, int milliseconds);

 private:
  struct FitOutcome {
    std::optional<HairstyleFit> fit;
    std::string error;
  };
  void setScale(double scale);
  void onFitDone();
  void onMeasureDone();

  DocumentSession& session_;
  const ShownResult& shown_;
  QString path_;
  std::shared_ptr<const StrandSet> raw_;
  std::shared_ptr<const StrandSet> scaled_;
  double scale_ = 1.0;
  double rawExtent_ = 0.0;
  bool fitting_ = false;
  bool measuring_ = false;
  std::optional<HairstyleDocument> fitted_;  ///< the fitted document until its result is shown
  std::optional<FitDistances> distances_;
  QFutureWatcher<FitOutcome> fitWatcher_;
  QFutureWatcher<std::optional<FitDistances>> measureWatcher_;
};

}  // namespace hf::app

Q_DECLARE_METATYPE(std::shared_ptr<const hf::StrandSet>)
Q_DECLARE_METATYPE(hf::FitDistances)
