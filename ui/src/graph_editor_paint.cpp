// The graph editor's painting (graph_editor.h): the channel list, the ruler with the playhead, the grid, and
// the layer of curves, handles and keys (redrawn only when what it shows changed).
#include <QPainter>
#include <algorithm>
#include <cmath>
#include <vector>

#include "graph_editor_style.h"
#include "pixel_raster.h"
#include "zoo/ui/graph_editor.h"

namespace zoo::ui {

using namespace graph_detail;

// ---- painting ---------------------------------------------------------------------------------------------

void GraphView::paint_grid(QPainter& p) const {
  const QRect g = graph_rect();
  const AnimationClip& clip = doc_->clip();
  p.fillRect(g, QColor(46, 48, 54));
  // Outside the clip's range: darker.
  const double xa = frame_to_x(clip.first_frame), xb = frame_to_x(clip.last_frame);
  if (xa > g.left()) p.fillRect(QRectF(g.left(), g.top(), xa - g.left(), g.height()), QColor(38, 40, 45));
  if (xb < g.right()) p.fillRect(QRectF(xb, g.top(), g.right() - xb + 1, g.height()), QColor(38, 40, 45));
  // Frame lines at the ruler's step, value lines with their labels.
  const double fstep = std::max(1.0, nice_step(50.0 * (view_.f1 - view_.f0) / g.width()));
  p.setPen(QColor(58, 60, 67));
  for (double f = std::ceil(view_.f0 / fstep) * fstep; f <= view_.f1; f += fstep)
    p.drawLine(QPointF(frame_to_x(f), g.top()), QPointF(frame_to_x(f), g.bottom()));
  const double vstep = nice_step(30.0 * (view_.v1 - view_.v0) / g.height());
  auto y_of = [&](double d) { return g.top() + g.height() - (d - view_.v0) * g.height() / (view_.v1 - view_.v0); };
  for (double v = std::ceil(view_.v0 / vstep) * vstep; v <= view_.v1; v += vstep) {
    const double y = y_of(v);
    const bool zero = std::abs(v) < 0.5 * vstep;
    p.setPen(zero ? QColor(80, 82, 90) : QColor(58, 60, 67));
    p.drawLine(QPointF(g.left(), y), QPointF(g.right(), y));
    p.setPen(QColor(140, 140, 145));
    p.drawText(QPointF(g.left() + 3, y - 2), QString::number(zero ? 0.0 : v, 'g', 4));
  }
}

void GraphView::paint_ruler(QPainter& p) const {
  const QRect g = graph_rect();
  p.fillRect(QRect(g.left(), 0, g.width(), kRulerHeight), QColor(34, 36, 40));
  const double fstep = std::max(1.0, nice_step(50.0 * (view_.f1 - view_.f0) / g.width()));
  p.setPen(QColor(190, 190, 190));
  for (double f = std::ceil(view_.f0 / fstep) * fstep; f <= view_.f1; f += fstep) {
    const double x = frame_to_x(f);
    p.drawLine(QPointF(x, kRulerHeight - 6), QPointF(x, kRulerHeight));
    p.drawText(QPointF(x + 3, kRulerHeight - 8), QString::number(f, 'g', 6));
  }
  // The playhead: a line over the graph, its frame in a tag in the ruler.
  const double cx = frame_to_x(doc_->current_frame());
  if (cx < g.left() || cx > g.right()) return;
  p.setPen(QPen(QColor(230, 70, 60), 2));
  p.drawLine(QPointF(cx, 0), QPointF(cx, height()));
  const QString num = QString::number(doc_->current_frame());
  const int tw = p.fontMetrics().horizontalAdvance(num) + 8;
  const QRectF tag(cx - tw / 2.0, 1, tw, kRulerHeight - 8);
  p.setBrush(QColor(230, 70, 60));
  p.setPen(Qt::NoPen);
  p.drawRoundedRect(tag, 3, 3);
  p.setPen(Qt::white);
  p.drawText(tag, Qt::AlignCenter, num);
}

void GraphView::paint_list(QPainter& p) const {
  const AnimationClip& clip = doc_->clip();
  p.fillRect(QRect(0, 0, kListWidth, height()), QColor(50, 52, 58));
  p.setClipRect(QRect(0, kRulerHeight, kListWidth, height() - kRulerHeight));
  const int sel_track = doc_->selected_joint() >= 0 ? doc_->track_of_joint(doc_->selected_joint()) : -1;
  for (int r = 0; r < static_cast<int>(rows_.size()); ++r) {
    const QRect rr = row_rect(r);
    if (rr.bottom() < kRulerHeight || rr.top() > height()) continue;
    const Row& row = rows_[static_cast<size_t>(r)];
    const QRect box = visibility_box(r);
    bool visible = true, any = false;
    if (row.channel) {
      visible = any = channel_visible(row.track, *row.channel);
    } else {
      for (const Curve& c : curves_)
        if (c.track == row.track) {
          visible = visible && channel_visible(c.track, c.channel);
          any = any || channel_visible(c.track, c.channel);
        }
    }
    if (!row.channel) {
      p.fillRect(rr, row.track == sel_track ? QColor(70, 78, 96) : QColor(60, 62, 70));
    }
    p.setPen(QColor(20, 20, 24));
    p.setBrush(visible ? QColor(200, 200, 205) : any ? QColor(120, 120, 125) : QColor(64, 66, 72));
    p.drawRect(box);
    QString text;
    if (row.channel) {
      p.fillRect(QRect(box.right() + 5, rr.top() + 5, 10, 8), channel_colour(*row.channel));
      text = channel_name(*row.channel);
      p.setPen(visible ? QColor(220, 220, 220) : QColor(130, 130, 130));
      p.drawText(QRect(box.right() + 20, rr.top(), kListWidth - box.right() - 24, kRowHeight),
                 Qt::AlignVCenter | Qt::AlignLeft, text);
    } else {
      const AnimationTrack& t = clip.tracks[static_cast<size_t>(row.track)];
      text = t.joint.empty() ? QString::fromStdString(t.label()) : QString::fromStdString(t.joint);
      if (t.extrapolation != Extrapolation::Constant)
        text += QStringLiteral("  (%1)").arg(QString::fromLatin1(extrapolation_name(t.extrapolation)));
      p.setPen(QColor(235, 235, 235));
      p.drawText(QRect(box.right() + 6, rr.top(), kListWidth - box.right() - 10, kRowHeight),
                 Qt::AlignVCenter | Qt::AlignLeft,
                 p.fontMetrics().elidedText(text, Qt::ElideRight, kListWidth - box.right() - 10));
    }
  }
  p.setClipping(false);
  if (rows_.empty()) {
    p.setPen(QColor(170, 170, 170));
    p.drawText(QRect(4, kRulerHeight, kListWidth - 8, 3 * kRowHeight),
               Qt::AlignLeft | Qt::AlignVCenter | Qt::TextWordWrap, tr("No keys yet: key a control point (I)."));
  }
  p.fillRect(QRect(0, 0, kListWidth, kRulerHeight), QColor(34, 36, 40));
  p.setPen(QColor(190, 190, 190));
  p.drawText(QRect(6, 0, kListWidth - 6, kRulerHeight), Qt::AlignVCenter | Qt::AlignLeft, tr("Channels"));
  p.setPen(QColor(30, 30, 34));
  p.drawLine(kListWidth - 1, 0, kListWidth - 1, height());
}

void GraphView::paint_layer(QImage& layer) const {
  const QRect g = graph_rect();
  const double dpr = layer.devicePixelRatio();
  const QRect g_px(QPoint(static_cast<int>(std::floor(g.left() * dpr)), static_cast<int>(std::floor(g.top() * dpr))),
                   QPoint(static_cast<int>(std::ceil((g.right() + 1) * dpr)) - 1,
                          static_cast<int>(std::ceil((g.bottom() + 1) * dpr)) - 1));
  {
    QPainter p(&layer);
    paint_grid(p);
  }

  // Curves: the selected joint's and those with selected keys in full, the others dimmed. Antialiased where
  // few curves are drawn (or for the highlighted ones); with many, the others are drawn aliased, straight
  // into the image (pixel_raster.h: QPainter's cost per segment would dominate, 30 tracks × 4 channels are
  // about 80k segments).
  const int sel_track = doc_->selected_joint() >= 0 ? doc_->track_of_joint(doc_->selected_joint()) : -1;
  auto active = [&](const Curve& c) { return c.track == sel_track || handles_shown({c.track, c.channel, 0}); };
  bool any_active = false;
  int shown = 0;
  for (const Curve& c : curves_) {
    any_active = any_active || (curve_shown(c) && active(c));
    shown += !c.line.isEmpty();
  }
  auto colour = [&](const Curve& c, bool on) {
    const QColor col = channel_colour(c.channel);
    if (on) return col;  // dimmed towards the background, opaque
    return QColor((col.red() * 45 + 46 * 55) / 100, (col.green() * 45 + 48 * 55) / 100,
                  (col.blue() * 45 + 54 * 55) / 100);
  };
  std::vector<const Curve*> antialiased;
  {
    pixel_raster::Canvas canvas(layer, g_px);
    for (const Curve& c : curves_) {
      if (c.line.isEmpty()) continue;
      const bool on = !any_active || active(c);
      if (shown <= kAntialiasedCurves || (on && any_active))
        antialiased.push_back(&c);
      else
        canvas.polyline(c.line, dpr, colour(c, on).rgb());
    }
  }

  QPainter p(&layer);
  p.setClipRect(g);
  p.setBrush(Qt::NoBrush);
  p.setRenderHint(QPainter::Antialiasing, true);
  for (const Curve* c : antialiased) {
    QPen pen(colour(*c, !any_active || active(*c)), 1.0);  // 1 px cosmetic: the raster engine's fast lines
    pen.setCosmetic(true);
    p.setPen(pen);
    p.drawPolyline(c->line);
  }

  // Handles of the curves with a selected key: a line from the key to each end, coloured by type.
  for (const Curve& c : curves_) {
    if (c.line.isEmpty() || c.channel == AnimationChannel::Rotation || !handles_shown({c.track, c.channel, 0}))
      continue;
    for (const CurveKey& ck : c.keys) {
      const QPointF kp(frame_to_x(ck.frame), value_to_y(c.track, c.channel, ck.value));
      if (kp.x() < g.left() - 200 || kp.x() > g.right() + 200) continue;
      const QColor hc = handle_colour(ck.handle_type);
      for (bool right : {false, true}) {
        const QPointF hp(frame_to_x(right ? ck.right_frame : ck.left_frame),
                         value_to_y(c.track, c.channel, right ? ck.right_value : ck.left_value));
        p.setPen(QPen(hc, 1.0));
        p.drawLine(kp, hp);
        p.setBrush(selection_.count({c.track, c.channel, ck.frame}) ? QColor(255, 255, 255) : QColor(40, 40, 40));
        p.drawEllipse(hp, kHandleRadius, kHandleRadius);
        p.setBrush(Qt::NoBrush);
      }
    }
  }
  p.end();

  // Keys: squares of whole device pixels, selected ones orange on top.
  pixel_raster::Canvas canvas(layer, g_px);
  const QRgb outline = qRgb(15, 15, 15), plain = qRgb(225, 225, 225), sel_outline = qRgb(255, 255, 255),
             sel_fill = qRgb(255, 170, 30);
  const int h = static_cast<int>(std::lround(kKeyHalf * dpr));
  auto square = [&](const QPoint& at, int half, QRgb c) {
    canvas.fill_rect(QRect(at.x() - half, at.y() - half, 2 * half + 1, 2 * half + 1), c);
  };
  std::vector<QPoint> selected;
  const double fx = g.width() / (view_.f1 - view_.f0), vy = g.height() / (view_.v1 - view_.v0);
  for (const Curve& c : curves_) {
    if (c.line.isEmpty()) continue;
    for (const CurveKey& ck : c.keys) {
      const double x = g.left() + (ck.frame - view_.f0) * fx;  // frame_to_x and value_to_y, for this curve
      if (x < g.left() - kKeyHalf || x > g.right() + kKeyHalf) continue;
      const double y = g.top() + g.height() - (display_of(c, ck.value) - view_.v0) * vy;
      if (!std::isfinite(y)) continue;
      const QPoint at(static_cast<int>(std::lround(x * dpr)),
                      static_cast<int>(std::lround(std::clamp(y, -1e6, 1e6) * dpr)));
      if (!selection_.empty() && selection_.count({c.track, c.channel, ck.frame})) {
        selected.push_back(at);
        continue;
      }
      square(at, h, outline);
      square(at, h - 1, plain);
    }
  }
  for (const QPoint& at : selected) {
    square(at, h + 1, sel_outline);
    square(at, h, sel_fill);
  }
}

void GraphView::paintEvent(QPaintEvent*) {
  rebuild_paths();
  const QRect g = graph_rect();
  // The graph's layer (grid, curves, handles, keys) is redrawn when they change; a repaint for the playhead,
  // a rubber band or focus only puts it back.
  const qreal dpr = devicePixelRatioF();  // the layer is widget-sized: drawn untransformed, the fast path
  const QSize px(static_cast<int>(std::ceil(width() * dpr)), static_cast<int>(std::ceil(height() * dpr)));
  if (!layer_valid_ || layer_.size() != px || layer_selection_ != selection_ ||
      layer_joint_ != doc_->selected_joint()) {
    if (layer_.size() != px) layer_ = QImage(px, QImage::Format_ARGB32_Premultiplied);
    layer_.setDevicePixelRatio(dpr);
    paint_layer(layer_);
    layer_valid_ = true;
    layer_selection_ = selection_;
    layer_joint_ = doc_->selected_joint();
  }
  QPainter p(this);
  p.drawImage(g.topLeft(), layer_, QRectF(g.topLeft() * dpr, g.size() * dpr));
  if (drag_ == Drag::Band) {
    p.setPen(QPen(palette().color(QPalette::Highlight), 1, Qt::DashLine));
    p.setBrush(QColor(80, 140, 255, 40));
    p.drawRect(band_);
  }
  paint_list(p);
  paint_ruler(p);
  if (hasFocus()) {
    p.setPen(QPen(palette().color(QPalette::Highlight), 1));
    p.setBrush(Qt::NoBrush);
    p.drawRect(rect().adjusted(0, 0, -1, -1));
  }
}

}  // namespace zoo::ui
