#pragma once
// The graph editor's drawing constants and helpers (graph_editor.cpp: curves and geometry;
// graph_editor_paint.cpp: painting).
#include <QColor>
#include <QLineF>
#include <QPolygonF>
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "zoo/animation_clip.h"

namespace zoo::ui::graph_detail {

constexpr int kKeyHalf = 3;              // half size of a key's square
constexpr double kHandleRadius = 3;      // a handle's round end
constexpr double kPadding = 0.08;        // frame all: margin around the content, as a fraction of the range
constexpr int kAntialiasedCurves = 24;   // up to this many curves drawn all antialiased
constexpr size_t kRotationSamples = 24;  // per rotation segment, sampled when the clip changes

inline QColor handle_colour(HandleType t) {  // Blender's handle colours, lightened for the dark background
  switch (t) {
    case HandleType::Auto: return QColor(230, 210, 70);
    case HandleType::AutoClamped: return QColor(235, 110, 110);
    case HandleType::Vector: return QColor(110, 210, 110);
    case HandleType::Aligned: return QColor(225, 130, 235);
    case HandleType::Free: return QColor(170, 170, 170);
  }
  return Qt::gray;
}

/// A readable grid step ≥ `min_step`: 1, 2 or 5 times a power of ten.
inline double nice_step(double min_step) {
  if (!(min_step > 0) || !std::isfinite(min_step)) return 1;
  const double e = std::pow(10.0, std::floor(std::log10(min_step)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * e >= min_step) return m * e;
  return 10 * e;
}

/// Appends the cubic Bézier p0 → p1 → p2 → p3 (pixels; p0 already in `line`) as points on the curve, as few
/// as keep the chords within a quarter pixel of it (Wang's bound on uniform subdivision): the drawn curve is
/// the cubic itself, flattened once per view rather than at every repaint.
inline void add_cubic(QPolygonF& line, const QPointF& p0, const QPointF& p1, const QPointF& p2, const QPointF& p3) {
  const QPointF d1 = p0 - 2 * p1 + p2, d2 = p1 - 2 * p2 + p3;
  const double m = std::sqrt(std::max(QPointF::dotProduct(d1, d1), QPointF::dotProduct(d2, d2)));
  constexpr double kTolerance = 0.25;  // px
  const int n = std::clamp(static_cast<int>(std::ceil(std::sqrt(0.75 * m / kTolerance))), 1, 256);
  for (int i = 1; i <= n; ++i) {
    const double u = double(i) / n, w = 1 - u;
    line << w * w * w * p0 + 3 * w * w * u * p1 + 3 * w * u * u * p2 + u * u * u * p3;
  }
}

}  // namespace zoo::ui::graph_detail
