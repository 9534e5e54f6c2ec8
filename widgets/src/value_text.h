// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: the read-only value labels and vector text that the statistics panel and the trace
// inspector share.
#pragma once

#include <Eigen/Core>
#include <QLabel>
#include <QString>

namespace hf::widgets::detail {

/// A value label named `name`: right-aligned, selectable, "–" until a value is set.
inline QLabel* valueLabel(const QString& name) {
  auto* label = new QLabel(QStringLiteral("–"));
  label->setObjectName(name);
  label->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  return label;
}

/// "(x, y, z)" with `decimals` digits after the point.
inline QString vectorText(const Eigen::Vector3d& v, int decimals) {
  return QStringLiteral("(%1, %2, %3)")
      .arg(v.x(), 0, 'f', decimals)
      .arg(v.y(), 0, 'f', decimals)
      .arg(v.z(), 0, 'f', decimals);
}

}  // namespace hf::widgets::detail
