#pragma once
// Opaque 1-pixel lines and solid rectangles written straight into a 32-bit QImage, for views that draw
// thousands of them per repaint (the graph editor's aliased curves and key squares). QPainter's raster
// engine pays a fixed cost per primitive (state, clipping, transform, span generation) that dominates for
// primitives a few pixels long; these write the pixels directly. Coordinates are device pixels: a point
// (x, y) lands on pixel (round(x), round(y)), the one QPainter's fillRect(QRect(round(x), round(y), 1, 1))
// fills. Everything is clipped to `clip`; a segment with a non-finite end draws nothing.
#include <QImage>
#include <QPolygonF>
#include <QRect>
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace zoo::ui::pixel_raster {

/// `image` must be Format_ARGB32_Premultiplied or Format_RGB32 and not shared (it is written in place).
class Canvas {
 public:
  Canvas(QImage& image, const QRect& clip)
      : bits_(image.bits()), stride_(image.bytesPerLine() / 4), clip_(clip.intersected(image.rect())) {}

  void fill_rect(const QRect& r, QRgb c) {
    const QRect q = r.intersected(clip_);
    for (int y = q.top(); y <= q.bottom(); ++y) std::fill_n(row(y) + q.left(), q.width(), c);
  }

  /// The segment a → b (device pixels), both ends drawn (Bresenham between the rounded ends).
  void line(QPointF a, QPointF b, QRgb c) {
    if (!clip_segment(a, b)) return;
    // Clipped to the rectangle grown by a pixel, so the coordinates are > -2: truncation after +2.5 rounds.
    auto round = [](double v) { return static_cast<int>(v + 2.5) - 2; };
    int x = round(a.x()), y = round(a.y());
    const int x1 = round(b.x()), y1 = round(b.y());
    const int dx = std::abs(x1 - x), dy = -std::abs(y1 - y), sx = x < x1 ? 1 : -1, sy = y < y1 ? 1 : -1;
    const int left = clip_.left(), right = clip_.right(), top = clip_.top(), bottom = clip_.bottom();
    for (int err = dx + dy;;) {
      if (x >= left && x <= right && y >= top && y <= bottom) row(y)[x] = c;
      if (x == x1 && y == y1) break;
      const int e2 = 2 * err;
      if (e2 >= dy) {
        err += dy;
        x += sx;
      }
      if (e2 <= dx) {
        err += dx;
        y += sy;
      }
    }
  }

  /// The polyline through `points` (widget coordinates, scaled by `scale` to device pixels).
  void polyline(const QPolygonF& points, double scale, QRgb c) {
    for (qsizetype i = 0; i + 1 < points.size(); ++i) line(points[i] * scale, points[i + 1] * scale, c);
  }

 private:
  QRgb* row(int y) { return reinterpret_cast<QRgb*>(bits_) + static_cast<qsizetype>(y) * stride_; }

  /// Liang–Barsky against the clip rectangle grown by a pixel: what is left is at most the rectangle's
  /// diagonal long (bounded work for any input). False when nothing is left.
  bool clip_segment(QPointF& a, QPointF& b) const {
    if (!std::isfinite(a.x()) || !std::isfinite(a.y()) || !std::isfinite(b.x()) || !std::isfinite(b.y())) return false;
    const double x0 = clip_.left() - 1.0, x1 = clip_.right() + 1.0, y0 = clip_.top() - 1.0, y1 = clip_.bottom() + 1.0;
    auto inside = [&](const QPointF& p) { return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1; };
    if (inside(a) && inside(b)) return true;  // the common case: no divisions
    const double dx = b.x() - a.x(), dy = b.y() - a.y();
    double t0 = 0, t1 = 1;
    auto edge = [&](double p, double q) {  // p·t ≤ q
      if (p == 0) return q >= 0;
      const double t = q / p;
      if (p < 0) {
        if (t > t1) return false;
        t0 = std::max(t0, t);
      } else {
        if (t < t0) return false;
        t1 = std::min(t1, t);
      }
      return true;
    };
    if (!edge(-dx, a.x() - x0) || !edge(dx, x1 - a.x()) || !edge(-dy, a.y() - y0) || !edge(dy, y1 - a.y()))
      return false;
    const QPointF a0 = a;
    a = a0 + t0 * QPointF(dx, dy);
    b = a0 + t1 * QPointF(dx, dy);
    return true;
  }

  uchar* bits_;
  qsizetype stride_;
  QRect clip_;
};

}  // namespace zoo::ui::pixel_raster
