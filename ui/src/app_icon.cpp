#include "zoo/ui/app_icon.h"

#include <QImageReader>
#include <QLinearGradient>
#include <QPainter>
#include <QPainterPath>
#include <QPixmap>

#include "zoo/ui/viewport.h"

namespace zoo::ui {
namespace {

// The SVG's drawing (256 by 256 units), painted.
QPixmap paint_icon(int size) {
  QPixmap pm(size, size);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setRenderHint(QPainter::Antialiasing);
  p.scale(size / 256.0, size / 256.0);

  QLinearGradient tile(0, 8, 0, 248);
  tile.setColorAt(0, QColor("#3b8fd1"));
  tile.setColorAt(1, QColor("#1d4f86"));
  p.setPen(Qt::NoPen);
  p.setBrush(tile);
  p.drawRoundedRect(QRectF(8, 8, 240, 240), 52, 52);
  QColor shadow("#0d2b4d");
  shadow.setAlphaF(0.45f);
  p.setBrush(shadow);
  p.drawEllipse(QPointF(128, 206), 86, 10);

  QLinearGradient body(0, 50, 0, 200);
  body.setColorAt(0, QColor("#f4f1ea"));
  body.setColorAt(1, QColor("#d6d0c4"));
  QPainterPath b;
  b.moveTo(58, 112);
  b.cubicTo(58, 86, 84, 74, 120, 76);
  b.cubicTo(146, 77, 160, 70, 172, 58);
  b.cubicTo(182, 48, 204, 50, 210, 66);
  b.cubicTo(216, 80, 214, 96, 206, 108);
  b.cubicTo(204, 122, 210, 136, 208, 150);
  b.lineTo(196, 150);
  b.cubicTo(196, 136, 194, 126, 188, 118);
  b.cubicTo(184, 128, 180, 136, 178, 146);
  b.lineTo(178, 200);
  b.lineTo(160, 200);
  b.lineTo(158, 152);
  b.cubicTo(142, 156, 110, 156, 96, 152);
  b.lineTo(94, 200);
  b.lineTo(76, 200);
  b.lineTo(72, 150);
  b.cubicTo(64, 144, 58, 130, 58, 112);
  b.closeSubpath();
  b.addPolygon(QPolygonF({QPointF(112, 152), QPointF(114, 200), QPointF(130, 200), QPointF(132, 154)}));
  b.addPolygon(QPolygonF({QPointF(138, 154), QPointF(140, 200), QPointF(156, 200), QPointF(156, 152)}));
  p.setBrush(body);
  p.drawPath(b);
  QPainterPath tail;
  tail.moveTo(60, 104);
  tail.cubicTo(46, 100, 40, 110, 36, 124);
  p.setBrush(Qt::NoBrush);
  p.setPen(QPen(QColor("#d6d0c4"), 7, Qt::SolidLine, Qt::RoundCap));
  p.drawPath(tail);

  const QColor ink("#1d3550");
  p.setPen(Qt::NoPen);
  p.setBrush(ink);
  p.drawEllipse(QPointF(194, 70), 4.5, 4.5);
  QColor bone = ink;
  bone.setAlphaF(0.9f);
  p.setPen(QPen(bone, 5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  p.drawPolyline(
      QPolygonF({QPointF(72, 112), QPointF(104, 104), QPointF(136, 104), QPointF(166, 94), QPointF(190, 72)}));
  p.drawLine(QPointF(84, 118), QPointF(84, 196));
  p.drawLine(QPointF(150, 112), QPointF(168, 196));
  p.setPen(Qt::NoPen);
  for (QPointF c :
       {QPointF(72, 112), QPointF(104, 104), QPointF(136, 104), QPointF(166, 94), QPointF(84, 196), QPointF(168, 196)})
    p.drawEllipse(c, 7, 7);
  p.setPen(QPen(Qt::white, 4));
  p.setBrush(QColor("#ff9a1f"));
  p.drawEllipse(QPointF(190, 72), 13, 13);
  return pm;
}

}  // namespace

QIcon app_icon() {
  init_resources();
  if (QImageReader::supportedImageFormats().contains("svg")) return QIcon(QStringLiteral(":/icons/zooworld.svg"));
  QIcon icon;
  for (int s : {16, 24, 32, 48, 64, 128, 256}) icon.addPixmap(paint_icon(s));
  return icon;
}

}  // namespace zoo::ui
