// SPDX-License-Identifier: GPL-3.0-or-later
#include "reference_fit.h"

#include <QDir>
#include <QFileInfo>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <exception>
#include <new>
#include <utility>

#include "document_session.h"
#include "hf/geometry/mesh.h"
#include "hf/io/strand_import.h"
#include "result_presenter.h"

namespace hf::app {
namespace {

/// Core's fit messages name the CLI's flags; the dialog's fields are named without dashes.
QString withoutFlags(const std::string& message) {
  return QString::fromStdString(message).replace(QStringLiteral("--"), QString());
}

constexpr double kMetresUpTo = 3.0;         ///< file units: a reference this small is in metres
constexpr double kCentimetresUpTo = 300.0;  ///< ... this small in centimetres

QString millimetres(double metres) { return QString::number(1e3 * metres, 'f', 1); }

}  // namespace

ReferenceFit::ReferenceFit(DocumentSession& session, const ShownResult& shown, QObject* parent)
    : QObject(parent), session_(session), shown_(shown) {
  qRegisterMetaType<std::shared_ptr<const hf::StrandSet>>();
  qRegisterMetaType<hf::FitDistances>();
  connect(&fitWatcher_, &QFutureWatcher<FitOutcome>::finished, this, &ReferenceFit::onFitDone);
  connect(&measureWatcher_, &QFutureWatcher<std::optional<FitDistances>>::finished, this,
          &ReferenceFit::onMeasureDone);
}

ReferenceFit::~ReferenceFit() {
  fitWatcher_.waitForFinished();
  measureWatcher_.waitForFinished();
}

bool ReferenceFit::open(const QString& path) {
  const QString title = tr("Open Reference Strands");
  try {
    auto imported = importStrands(QFileInfo(path).absoluteFilePath().toStdString());
    if (!imported) {
      emit fileError(title, QString::fromStdString(imported.error().message));
      return false;
    }
    if (imported->strands.strandCount() == 0) {
      emit fileError(
          title,
          tr("%1: holds no strand of two points or more").arg(QDir::toNativeSeparators(path)));
      return false;
    }
    Box3 box;
    for (const auto& p : imported->strands.points) box.extend(p);
    rawExtent_ = (box.max - box.min).maxCoeff();
    raw_ = std::make_shared<const StrandSet>(std::move(imported->strands));
    path_ = path;
    fitted_.reset();
    distances_.reset();
    scale_ = 0.0;  // setScale always redraws
    setScale(suggestedScale(rawExtent_));
    QString message = tr("Reference: %1 strands, %2 points from %3")
                          .arg(raw_->strandCount())
                          .arg(raw_->pointCount())
                          .arg(QFileInfo(path).fileName());
    if (scale_ == 0.01) message += tr(", read as centimetres");
    if (scale_ == 0.001) message += tr(", read as millimetres");
    if (imported->skipped > 0) message += tr(" (%1 of one point left out)").arg(imported->skipped);
    emit status(message, 8000);
    return true;
  } catch (const std::bad_alloc&) {
    emit fileError(title, tr("%1: out of memory").arg(QDir::toNativeSeparators(path)));
  } catch (const std::exception& e) {
    emit fileError(title, tr("%1: %2").arg(QDir::toNativeSeparators(path), e.what()));
  }
  return false;
}

void ReferenceFit::clear() {
  raw_ = nullptr;
  scaled_ = nullptr;
  path_.clear();
  rawExtent_ = 0.0;
  scale_ = 1.0;
  fitted_.reset();
  distances_.reset();
  emit referenceChanged(nullptr);
}

void ReferenceFit::setScale(double scale) {
  if (!raw_ || scale == scale_) return;
  scale_ = scale;
  scaled_ = scale == 1.0 ? raw_ : std::make_shared<const StrandSet>(scaledStrands(*raw_, scale));
  emit referenceChanged(scaled_);
}

bool ReferenceFit::fit(const FitOptions& options) {
  if (!raw_) {
    emit error(tr("Fit: open reference strands first (File > Open Reference Strands…)"));
    return false;
  }
  if (busy()) {
    emit error(tr("Fit: the last fit is still running or being measured"));
    return false;
  }
  const HairstyleDocument base = session_.document();
  if (!shown_.headIsCurrent(base)) {
    emit error(tr("Fit: wait until the document's head is shown"));
    return false;
  }
  if (options.scale > 0.0) setScale(options.scale);
  fitting_ = true;
  fitted_.reset();
  distances_.reset();
  fitWatcher_.setFuture(QtConcurrent::run([raw = raw_, head = shown_.result->head, base, options] {
    FitOutcome out;
    // A worker thread: every exception stops here.
    try {
      auto fitted = fitHairstyle(*raw, *head, base, options);
      if (fitted) {
        out.fit = std::move(*fitted);
      } else {
        out.error = fitted.error().message;
      }
    } catch (const std::bad_alloc&) {
      out.error = "fit: out of memory";
    } catch (const std::exception& e) {
      out.error = std::string("fit: ") + e.what();
    }
    return out;
  }));
  emit fitStarted();
  emit status(
      tr("Fitting %1 guides to %2 reference strands…").arg(options.guides).arg(raw_->strandCount()),
      0);
  return true;
}

void ReferenceFit::onFitDone() {
  fitting_ = false;
  FitOutcome out = fitWatcher_.result();
  if (!out.fit) {
    emit error(withoutFlags(out.error));
    emit fitFinished(false);
    return;
  }
  fitted_ = out.fit->document;
  std::size_t curls = 0;
  for (const FitGuide& g : out.fit->guides) curls += g.curl ? 1 : 0;
  session_.push(out.fit->document, tr("Fit Hairstyle to Reference"));
  QString message = tr("Fitted %1 guides (%2 curled) to %3 strands")
                        .arg(out.fit->guides.size())
                        .arg(curls)
                        .arg(out.fit->used);
  if (out.fit->leftOut > 0)
    message += tr("; %1 left out (root off the scalp)").arg(out.fit->leftOut);
  emit status(message + tr("; growing…"), 0);
  emit fitFinished(true);
}

void ReferenceFit::resultShown(const HairstyleDocument& document,
                               const std::shared_ptr<const PipelineResult>& result) {
  if (!fitted_ || !scaled_ || !result || measuring_ || !(document == *fitted_)) return;
  fitted_.reset();
  const StrandSet grown = result->allStrands();
  if (grown.pointCount() == 0) {
    emit error(tr("Fit: the fitted document grew no hair"));
    return;
  }
  measuring_ = true;
  measureWatcher_.setFuture(
      QtConcurrent::run([input = scaled_, grown]() -> std::optional<FitDistances> {
        try {
          return fitDistances(*input, grown);
        } catch (const std::exception&) {
          return std::nullopt;  // only bad_alloc is possible: reported below
        }
      }));
}

void ReferenceFit::onMeasureDone() {
  measuring_ = false;
  distances_ = measureWatcher_.result();
  if (!distances_) {
    emit error(tr("Fit: out of memory measuring the distances"));
    return;
  }
  emit distancesMeasured(*distances_);
  emit status(QString(), 0);  // the "growing…" note; the distances have their own label
}

double ReferenceFit::suggestedScale(double extent) {
  if (extent <= kMetresUpTo) return 1.0;
  return extent <= kCentimetresUpTo ? 0.01 : 0.001;
}

QString ReferenceFit::describe(const FitDistances& d) {
  return tr("Fit: reference → hair %1 mm mean, %2 mm p90 · hair → reference %3 mm mean, "
            "%4 mm p90")
      .arg(millimetres(d.inputToGrown.mean), millimetres(d.inputToGrown.p90),
           millimetres(d.grownToInput.mean), millimetres(d.grownToInput.p90));
}

}  // namespace hf::app
