#include "zoo/ui/timeline.h"

#include "zoo/ui/action_manager.h"
#include "zoo/ui/graph_editor.h"

#include <QAction>
#include <QButtonGroup>
#include <QCheckBox>
#include <QContextMenuEvent>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QHelpEvent>
#include <QKeyEvent>
#include <QLabel>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStackedWidget>
#include <QStyle>
#include <QTimer>
#include <QToolButton>
#include <QToolTip>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <tuple>

namespace zoo::ui {

namespace {

constexpr int kKeyRadius = 6;  // half size of a key's diamond; also the click tolerance

/// The diamond (smooth), triangle (linear) or square (constant) of a key centred at `c`.
QPainterPath key_shape(Interpolation i, QPointF c) {
  const double r = kKeyRadius;
  QPainterPath p;
  switch (i) {
    case Interpolation::Smooth:
      p.moveTo(c.x(), c.y() - r);
      p.lineTo(c.x() + r, c.y());
      p.lineTo(c.x(), c.y() + r);
      p.lineTo(c.x() - r, c.y());
      break;
    case Interpolation::Linear:
      p.moveTo(c.x(), c.y() - r);
      p.lineTo(c.x() + r, c.y() + r * 0.8);
      p.lineTo(c.x() - r, c.y() + r * 0.8);
      break;
    case Interpolation::Constant: p.addRect(QRectF(c.x() - r * 0.8, c.y() - r * 0.8, 1.6 * r, 1.6 * r)); break;
  }
  p.closeSubpath();
  return p;
}

QColor key_colour(Interpolation i) {
  switch (i) {
    case Interpolation::Smooth: return QColor(120, 180, 255);
    case Interpolation::Linear: return QColor(130, 220, 140);
    case Interpolation::Constant: return QColor(200, 200, 200);
  }
  return Qt::gray;
}

}  // namespace

// ---- TimelineView ----------------------------------------------------------------------------------------

TimelineView::TimelineView(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  setObjectName(QStringLiteral("timelineView"));
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setToolTip(
      tr("Drag in the ruler to scrub. Keys: ◆ smooth, ▲ linear, ■ constant (right-click to change). "
         "Click / Shift+click / drag a box to select keys, drag them to move, Delete, Ctrl+C, Ctrl+V."));
  connect(doc_, &Document::changed, this, [this](const DocumentChange& c) {
    if (!c.any(DocumentChange::Clip | DocumentChange::Handles | DocumentChange::Skeleton | DocumentChange::Reset))
      return;
    rebuild_rows();
    update();
  });
  connect(doc_, &Document::currentFrameChanged, this, [this] { update(); });
  connect(doc_, &Document::keySelectionChanged, this, [this] { update(); });
  connect(doc_, &Document::selectionChanged, this, [this] { update(); });
  rebuild_rows();
}

void TimelineView::rebuild_rows() {
  rows_.clear();
  const AnimationClip& c = doc_->clip();
  // Handles and tracked joints, in joint order; then tracks the skeleton cannot show.
  std::vector<int> joints;
  for (const auto& kv : doc_->handle_targets()) joints.push_back(kv.first);
  std::vector<int> other_tracks;
  for (int t = 0; t < static_cast<int>(c.tracks.size()); ++t) {
    const int j = doc_->joint_of_track(t);
    if (j >= 0) {
      if (std::find(joints.begin(), joints.end(), j) == joints.end()) joints.push_back(j);
    } else {
      other_tracks.push_back(t);
    }
  }
  std::sort(joints.begin(), joints.end());
  for (int j : joints)
    rows_.push_back({j, doc_->track_of_joint(j), QString::fromStdString(doc_->skeleton().joint(j).name)});
  for (int t : other_tracks) rows_.push_back({-1, t, QString::fromStdString(c.tracks[static_cast<size_t>(t)].label())});
  updateGeometry();
}

int TimelineView::row_of_track(int track) const {
  for (size_t r = 0; r < rows_.size(); ++r)
    if (rows_[r].track == track && track >= 0) return static_cast<int>(r);
  return -1;
}

TimelineView::OutOfRange TimelineView::keys_outside_range(int track) const {
  const AnimationClip& c = doc_->clip();
  OutOfRange r;
  if (track < 0 || track >= static_cast<int>(c.tracks.size())) return r;
  for (const AnimationKey& k : c.tracks[static_cast<size_t>(track)].keys) {
    r.before += k.frame < c.first_frame;
    r.after += k.frame > c.last_frame;
  }
  return r;
}

QPoint TimelineView::outside_marker_position(int row, bool after) const {
  return QPoint(after ? width() - 6 : kLabelWidth + 5, row_center_y(row));
}

QString TimelineView::outside_marker_tooltip(const QPoint& pos) const {
  const AnimationClip& c = doc_->clip();
  for (int row = 0; row < static_cast<int>(rows_.size()); ++row) {
    const OutOfRange out = keys_outside_range(rows_[static_cast<size_t>(row)].track);
    if (out.before && (pos - outside_marker_position(row, false)).manhattanLength() <= 8)
      return tr("%n key(s) before frame %1, outside the clip's range", nullptr, out.before).arg(c.first_frame);
    if (out.after && (pos - outside_marker_position(row, true)).manhattanLength() <= 8)
      return tr("%n key(s) after frame %1, outside the clip's range", nullptr, out.after).arg(c.last_frame);
  }
  return {};
}

double TimelineView::frame_to_x(double frame) const {
  const AnimationClip& c = doc_->clip();
  const double left = kLabelWidth + 10, right = std::max(left + 10.0, width() - 12.0);
  const double span = std::max(1, c.last_frame - c.first_frame);
  return left + (frame - c.first_frame) * (right - left) / span;
}

double TimelineView::x_to_frame(double x) const {
  const AnimationClip& c = doc_->clip();
  const double left = kLabelWidth + 10, right = std::max(left + 10.0, width() - 12.0);
  const double span = std::max(1, c.last_frame - c.first_frame);
  return c.first_frame + (x - left) * span / (right - left);
}

QPoint TimelineView::key_position(int track, double frame) const {
  const int row = row_of_track(track);
  return QPoint(static_cast<int>(std::lround(frame_to_x(frame))), row < 0 ? -100 : row_center_y(row));
}

std::optional<KeyRef> TimelineView::key_at(const QPoint& pos) const {
  const AnimationClip& c = doc_->clip();
  std::optional<KeyRef> best;
  int best_d = kKeyRadius + 2;
  for (const Row& r : rows_) {
    if (r.track < 0) continue;
    for (const AnimationKey& k : c.tracks[static_cast<size_t>(r.track)].keys) {
      const QPoint p = key_position(r.track, k.frame);
      if (p.x() <= kLabelWidth || p.x() >= width()) continue;  // outside the shown range: not drawn, not hit
      const int d = std::max(std::abs(p.x() - pos.x()), std::abs(p.y() - pos.y()));
      if (d <= best_d) {
        best_d = d;
        best = KeyRef{r.track, k.frame};
      }
    }
  }
  return best;
}

QSize TimelineView::sizeHint() const {
  return QSize(800, kRulerHeight + std::max<int>(4, static_cast<int>(rows_.size())) * kRowHeight + 6);
}
QSize TimelineView::minimumSizeHint() const { return QSize(kLabelWidth + 200, kRulerHeight + 2 * kRowHeight); }

void TimelineView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing, true);
  const QPalette& pal = palette();
  p.fillRect(rect(), QColor(44, 46, 52));
  const AnimationClip& c = doc_->clip();

  // Rows (alternating), labels; the selected joint's row is highlighted; a row whose pose was changed and not
  // keyed has an orange label (Blender's convention), as has the frame number.
  const std::set<int> unkeyed = doc_->unkeyed_tracks();
  const QColor orange(255, 150, 40);
  for (size_t r = 0; r < rows_.size(); ++r) {
    const QRect row(0, kRulerHeight + static_cast<int>(r) * kRowHeight, width(), kRowHeight);
    QColor bg = (r % 2) ? QColor(50, 52, 58) : QColor(56, 58, 64);
    if (rows_[r].joint >= 0 && rows_[r].joint == doc_->selected_joint()) bg = QColor(70, 78, 96);
    p.fillRect(row, bg);
    p.setPen(unkeyed.count(rows_[r].track) ? orange
             : rows_[r].track >= 0         ? QColor(230, 230, 230)
                                           : QColor(160, 160, 160));
    p.drawText(row.adjusted(6, 0, -(width() - kLabelWidth), 0), Qt::AlignVCenter | Qt::AlignLeft,
               p.fontMetrics().elidedText(rows_[r].label, Qt::ElideRight, kLabelWidth - 10));
  }
  if (rows_.empty()) {
    p.setPen(QColor(170, 170, 170));
    p.drawText(QRect(kLabelWidth, kRulerHeight, width() - kLabelWidth, height() - kRulerHeight), Qt::AlignCenter,
               doc_->has_skeleton() ? tr("No control points: select a joint and press C, then I to key it.")
                                    : tr("No skeleton: import one to animate."));
  }
  p.setPen(QColor(30, 30, 34));
  p.drawLine(kLabelWidth, kRulerHeight, kLabelWidth, height());

  // Ruler: ticks every frame when there is room, labels at a readable step.
  p.fillRect(QRect(0, 0, width(), kRulerHeight), QColor(34, 36, 40));
  const double px_per_frame = frame_to_x(c.first_frame + 1) - frame_to_x(c.first_frame);
  int step = 1;
  for (int s : {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000})
    if (s * px_per_frame >= 40) {
      step = s;
      break;
    } else {
      step = s;
    }
  p.setPen(QColor(150, 150, 150));
  for (int f = c.first_frame; f <= c.last_frame; ++f) {
    const double x = frame_to_x(f);
    const bool labelled = (f - c.first_frame) % step == 0 || f == c.last_frame;
    if (px_per_frame >= 4 || labelled)
      p.drawLine(QPointF(x, kRulerHeight - (labelled ? 9 : 4)), QPointF(x, kRulerHeight));
    if (labelled && (f == c.first_frame || f == c.last_frame || frame_to_x(c.last_frame) - x > 25))
      p.drawText(QRectF(x - 20, 1, 40, kRulerHeight - 10), Qt::AlignCenter, QString::number(f));
    if (labelled && !rows_.empty()) {  // faint grid line through the rows
      p.save();
      p.setPen(QColor(255, 255, 255, 18));
      p.drawLine(QPointF(x, kRulerHeight), QPointF(x, kRulerHeight + static_cast<double>(rows_.size()) * kRowHeight));
      p.restore();
    }
  }

  // Keys (those outside the clip's range are clipped: they stay in the clip, evaluated before / after it,
  // and an arrow at the row's end says they are there).
  p.save();
  p.setClipRect(QRect(kLabelWidth + 1, kRulerHeight, width() - kLabelWidth - 1, height() - kRulerHeight));
  const KeySelection& sel = doc_->selected_keys();
  for (const Row& r : rows_) {
    if (r.track < 0) continue;
    for (const AnimationKey& k : c.tracks[static_cast<size_t>(r.track)].keys) {
      const QPoint pos = key_position(r.track, k.frame);
      const bool selected = sel.count({r.track, k.frame}) > 0;
      p.setPen(QPen(selected ? QColor(255, 255, 255) : QColor(20, 20, 20), selected ? 2.0 : 1.0));
      p.setBrush(selected ? QColor(255, 190, 40) : key_colour(k.interpolation));
      p.drawPath(key_shape(k.interpolation, pos));
    }
    // Keys beyond the range: an arrow pointing off the row's end.
    const OutOfRange out = keys_outside_range(r.track);
    const int row = static_cast<int>(&r - rows_.data());
    for (const bool after : {false, true}) {
      if (!(after ? out.after : out.before)) continue;
      const QPoint m = outside_marker_position(row, after);
      const double d = after ? 4.0 : -4.0;
      QPainterPath arrow;
      arrow.moveTo(m.x() + d, m.y());
      arrow.lineTo(m.x() - d, m.y() - 5.0);
      arrow.lineTo(m.x() - d, m.y() + 5.0);
      arrow.closeSubpath();
      p.setPen(Qt::NoPen);
      p.setBrush(QColor(200, 200, 200));
      p.drawPath(arrow);
    }
  }
  p.restore();

  // Current-frame cursor, with its number in the ruler.
  const double cx = frame_to_x(doc_->current_frame());
  p.setPen(QPen(QColor(230, 70, 60), 2));
  p.drawLine(QPointF(cx, 0), QPointF(cx, height()));
  const QString num = QString::number(doc_->current_frame());
  const int tw = p.fontMetrics().horizontalAdvance(num) + 8;
  const QRectF tag(cx - tw / 2.0, 1, tw, kRulerHeight - 8);
  p.setBrush(unkeyed.empty() ? QColor(230, 70, 60) : orange);
  p.setPen(Qt::NoPen);
  p.drawRoundedRect(tag, 3, 3);
  p.setPen(Qt::white);
  p.drawText(tag, Qt::AlignCenter, num);

  if (drag_ == Drag::Band) {
    p.setPen(QPen(pal.color(QPalette::Highlight), 1, Qt::DashLine));
    p.setBrush(QColor(80, 140, 255, 40));
    p.drawRect(band_);
  }
  if (hasFocus()) {
    p.setPen(QPen(pal.color(QPalette::Highlight), 1));
    p.setBrush(Qt::NoBrush);
    p.drawRect(rect().adjusted(0, 0, -1, -1));
  }
}

void TimelineView::scrub_to(double x) {
  doc_->set_current_frame(static_cast<int>(std::lround(x_to_frame(x))), /*exact=*/false);
}

void TimelineView::mousePressEvent(QMouseEvent* e) {
  setFocus(Qt::MouseFocusReason);
  if (e->button() != Qt::LeftButton) return;
  const QPoint pos = e->position().toPoint();
  press_pos_ = pos;
  const bool shift = e->modifiers() & Qt::ShiftModifier;
  if (pos.y() < kRulerHeight && pos.x() > kLabelWidth) {  // the ruler: scrub
    drag_ = Drag::Scrub;
    Q_EMIT scrubbing(true);
    scrub_to(pos.x());
    return;
  }
  const int row = (pos.y() - kRulerHeight) / kRowHeight;
  if (pos.x() <= kLabelWidth) {  // a row's label selects its joint
    if (pos.y() >= kRulerHeight && row < static_cast<int>(rows_.size()) && rows_[static_cast<size_t>(row)].joint >= 0)
      doc_->set_selected_joint(rows_[static_cast<size_t>(row)].joint);
    return;
  }
  if (auto key = key_at(pos)) {
    KeySelection sel = doc_->selected_keys();
    if (shift) {
      if (!sel.erase(*key)) sel.insert(*key);
      doc_->set_selected_keys(std::move(sel));
      drag_ = Drag::None;
      return;
    }
    if (!sel.count(*key)) doc_->set_selected_keys({*key});
    const int j = doc_->joint_of_track(key->track);
    if (j >= 0) doc_->set_selected_joint(j);
    drag_ = Drag::Keys;
    key_drag_key_ = 0;
    applied_delta_ = 0;
    return;
  }
  drag_ = Drag::Band;
  band_additive_ = shift;
  band_base_ = shift ? doc_->selected_keys() : KeySelection{};
  band_ = QRect(pos, pos);
  if (!shift) doc_->set_selected_keys({});
  update();
}

void TimelineView::mouseMoveEvent(QMouseEvent* e) {
  const QPoint pos = e->position().toPoint();
  switch (drag_) {
    case Drag::Scrub: scrub_to(pos.x()); break;
    case Drag::Keys: {
      const int delta = static_cast<int>(std::lround(x_to_frame(pos.x()) - x_to_frame(press_pos_.x())));
      if (delta == applied_delta_) break;
      if (key_drag_key_ == 0) key_drag_key_ = doc_->begin_key_drag();
      if (doc_->move_selected_keys(delta - applied_delta_, key_drag_key_)) applied_delta_ = delta;
      break;
    }
    case Drag::Band: {
      band_ = QRect(press_pos_, pos).normalized();
      KeySelection sel = band_base_;
      const AnimationClip& c = doc_->clip();
      for (const Row& r : rows_) {
        if (r.track < 0) continue;
        for (const AnimationKey& k : c.tracks[static_cast<size_t>(r.track)].keys)
          if (band_.adjusted(-kKeyRadius, -kKeyRadius, kKeyRadius, kKeyRadius).contains(key_position(r.track, k.frame)))
            sel.insert({r.track, k.frame});
      }
      doc_->set_selected_keys(std::move(sel));
      update();
      break;
    }
    case Drag::None: break;
  }
}

void TimelineView::mouseReleaseEvent(QMouseEvent* e) {
  if (e->button() != Qt::LeftButton) return;
  const Drag was = drag_;
  drag_ = Drag::None;
  switch (was) {
    case Drag::Scrub:
      Q_EMIT scrubbing(false);
      doc_->pose_current_frame_exactly();  // the playhead is at rest: the frame as bake() poses it
      break;
    case Drag::Keys:
      if (key_drag_key_ != 0) doc_->end_key_drag();
      key_drag_key_ = 0;
      break;
    case Drag::Band: update(); break;
    case Drag::None: break;
  }
}

bool TimelineView::event(QEvent* e) {
  if (e->type() == QEvent::ToolTip) {  // the arrows for keys outside the range say what they stand for
    auto* h = static_cast<QHelpEvent*>(e);
    const QString tip = outside_marker_tooltip(h->pos());
    if (!tip.isEmpty()) {
      QToolTip::showText(h->globalPos(), tip, this);
      return true;
    }
  }
  // The dope sheet's own keys win over the window's shortcuts (Delete deletes a joint in the viewport).
  if (e->type() == QEvent::ShortcutOverride) {
    auto* k = static_cast<QKeyEvent*>(e);
    if (k->key() == Qt::Key_Delete || k->key() == Qt::Key_Backspace || k->matches(QKeySequence::Copy) ||
        k->matches(QKeySequence::Paste)) {
      e->accept();
      return true;
    }
  }
  return QWidget::event(e);
}

void TimelineView::keyPressEvent(QKeyEvent* e) {
  if (e->key() == Qt::Key_Delete || e->key() == Qt::Key_Backspace) {
    doc_->delete_selected_keys();
  } else if (e->matches(QKeySequence::Copy)) {
    doc_->copy_selected_keys();
  } else if (e->matches(QKeySequence::Paste)) {
    doc_->paste_keys();
  } else {
    QWidget::keyPressEvent(e);
    return;
  }
  e->accept();
}

void TimelineView::contextMenuEvent(QContextMenuEvent* e) {
  if (auto key = key_at(e->pos()); key && !doc_->selected_keys().count(*key)) doc_->set_selected_keys({*key});
  const bool any = !doc_->selected_keys().empty();
  QMenu menu(this);
  menu.setObjectName(QStringLiteral("timelineMenu"));
  for (auto [i, text] :
       {std::pair{Interpolation::Constant, tr("&Constant (step)")}, std::pair{Interpolation::Linear, tr("&Linear")},
        std::pair{Interpolation::Smooth, tr("&Smooth")}}) {
    QAction* a = menu.addAction(text, this, [this, i = i] { doc_->set_selected_keys_interpolation(i); });
    a->setEnabled(any);
  }
  menu.addSeparator();
  menu.addAction(tr("Copy Keys"), QKeySequence::Copy, this, [this] { doc_->copy_selected_keys(); })->setEnabled(any);
  menu.addAction(tr("Paste Keys at Frame %1").arg(doc_->current_frame()), QKeySequence::Paste, this,
                 [this] { doc_->paste_keys(); })
      ->setEnabled(doc_->has_copied_keys());
  menu.addAction(tr("Delete Keys"), QKeySequence::Delete, this, [this] { doc_->delete_selected_keys(); })
      ->setEnabled(any);
  menu.exec(e->globalPos());
}

// ---- TimelinePanel ---------------------------------------------------------------------------------------

TimelinePanel::TimelinePanel(Document* doc, QWidget* parent)
    : QWidget(parent), doc_(doc), view_(new TimelineView(doc, this)), timer_(new QTimer(this)) {
  setObjectName(QStringLiteral("timelinePanel"));
  auto* bar = new QHBoxLayout;
  bar->setContentsMargins(4, 2, 4, 2);

  play_ = new QToolButton(this);
  play_->setObjectName(QStringLiteral("timelinePlay"));
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  play_->setToolTip(tr("Play / pause (Space)"));
  connect(play_, &QToolButton::clicked, this, &TimelinePanel::toggle_playback);
  bar->addWidget(play_);

  record_ = new QToolButton(this);
  record_->setObjectName(QStringLiteral("timelineAutoKey"));
  record_->setCheckable(true);
  record_->setText(QStringLiteral("●"));
  record_->setToolTip(tr("Auto-key (N): every pose change keys what it changed at the current frame"));
  record_->setStyleSheet(
      QStringLiteral("QToolButton { color: #999; font-size: 14px; } "
                     "QToolButton:checked { color: #ff4030; background: #5a2a28; }"));
  connect(record_, &QToolButton::toggled, this, [this](bool on) { doc_->set_auto_key(on); });
  connect(doc_, &Document::autoKeyChanged, this, [this](bool on) {
    const QSignalBlocker b(record_);
    record_->setChecked(on);
  });
  bar->addWidget(record_);

  loop_ = new QCheckBox(tr("Loop"), this);
  loop_->setObjectName(QStringLiteral("timelineLoop"));
  loop_->setChecked(true);
  bar->addWidget(loop_);

  auto label = [this, bar](const QString& t) { bar->addWidget(new QLabel(t, this)); };
  label(tr("fps"));
  fps_ = new QDoubleSpinBox(this);
  fps_->setObjectName(QStringLiteral("timelineFps"));
  fps_->setRange(1, 240);
  fps_->setDecimals(2);
  fps_->setKeyboardTracking(false);
  bar->addWidget(fps_);
  label(tr("first"));
  first_ = new QSpinBox(this);
  first_->setObjectName(QStringLiteral("timelineFirst"));
  first_->setRange(-100000, 100000);
  first_->setKeyboardTracking(false);
  bar->addWidget(first_);
  label(tr("last"));
  last_ = new QSpinBox(this);
  last_->setObjectName(QStringLiteral("timelineLast"));
  last_->setRange(-100000, 100000);
  last_->setKeyboardTracking(false);
  bar->addWidget(last_);
  label(tr("frame"));
  frame_ = new QSpinBox(this);
  frame_->setObjectName(QStringLiteral("timelineFrame"));
  frame_->setKeyboardTracking(false);
  bar->addWidget(frame_);
  bar->addStretch(1);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("timelineStatus"));
  bar->addWidget(status_);

  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
  lay->setSpacing(0);
  lay->addLayout(bar);
  // Two views of the clip, one shown: the dope sheet and the graph editor (graph_editor.h).
  auto* pages = new QStackedWidget(this);
  pages->setObjectName(QStringLiteral("timelinePages"));
  pages->addWidget(view_);
  pages->addWidget(new GraphEditor(doc_, pages));
  auto* views = new QButtonGroup(this);
  for (const auto& [page, text, name] : {std::tuple{0, tr("Dope Sheet"), "timelineDopeSheetButton"},
                                         std::tuple{1, tr("Graph"), "timelineGraphButton"}}) {
    auto* b = new QToolButton(this);
    b->setObjectName(QLatin1String(name));
    b->setText(text);
    b->setCheckable(true);
    b->setChecked(page == 0);
    b->setToolTip(tr("Show the dope sheet (keys per control point) or the graph editor (curves per channel)"));
    views->addButton(b, page);
    bar->insertWidget(page, b);
  }
  connect(views, &QButtonGroup::idClicked, pages, &QStackedWidget::setCurrentIndex);
  lay->addWidget(pages, 1);

  // Timing edits are undoable document edits; a refused one (first > last) puts the boxes back. Arrow steps
  // of one box merge into one undo step until it finishes editing (Enter, focus out).
  auto timing = [this](int field) {
    int& key = timing_merge_key_[field];
    if (key == 0) key = doc_->new_merge_key();
    if (!doc_->set_clip_timing(fps_->value(), first_->value(), last_->value(), key)) sync_from_document();
  };
  connect(fps_, &QDoubleSpinBox::valueChanged, this, [timing] { timing(0); });
  connect(first_, &QSpinBox::valueChanged, this, [timing] { timing(1); });
  connect(last_, &QSpinBox::valueChanged, this, [timing] { timing(2); });
  for (QAbstractSpinBox* box : std::initializer_list<QAbstractSpinBox*>{fps_, first_, last_})
    connect(box, &QAbstractSpinBox::editingFinished, this, [this] { std::fill_n(timing_merge_key_, 3, 0); });
  connect(frame_, &QSpinBox::valueChanged, this, [this](int f) {
    if (f != doc_->current_frame()) doc_->set_current_frame(f, /*exact=*/!playing_);  // a typed frame: exact
  });

  // Window-wide keys, from the key table (key_bindings.h: the main window's menus and shortcut list too).
  const auto actions = make_actions(ActionScope::Timeline, this);
  auto on = [&](const char* id, auto slot) { connect(actions.at(QLatin1String(id)), &QAction::triggered, this, slot); };
  on("actionPlayPause", [this] { toggle_playback(); });
  on("actionInsertKey", [this] { doc_->insert_key(false); });
  on("actionInsertKeyAll", [this] { doc_->insert_key(true); });
  on("actionPreviousKey", [this] { jump_to_key(false); });
  on("actionNextKey", [this] { jump_to_key(true); });

  timer_->setObjectName(QStringLiteral("timelineTimer"));
  timer_->setTimerType(Qt::PreciseTimer);
  connect(timer_, &QTimer::timeout, this, &TimelinePanel::tick);

  connect(doc_, &Document::changed, this, [this](const DocumentChange& c) {
    if (c.has(DocumentChange::Reset)) pause();
    if (c.any(DocumentChange::Reset | DocumentChange::Clip)) sync_from_document();
    if (c.has(DocumentChange::Pose)) show_unkeyed();
  });
  connect(doc_, &Document::currentFrameChanged, this, [this] {
    const QSignalBlocker b(frame_);
    frame_->setValue(doc_->current_frame());
    update_status();
  });
  sync_from_document();
}

void TimelinePanel::show_unkeyed() {
  // An unkeyed pose change turns the frame number orange (and the track rows, TimelineView).
  const bool unkeyed = !doc_->unkeyed_tracks().empty();
  frame_->setStyleSheet(unkeyed ? QStringLiteral("QSpinBox { color: #ff9628; font-weight: bold; }") : QString());
  frame_->setToolTip(unkeyed ? tr("The pose at this frame was changed and not keyed: I keys it, N turns auto-key on")
                             : QString());
  view_->update();
}

void TimelinePanel::sync_from_document() {
  const AnimationClip& c = doc_->clip();
  const QSignalBlocker b1(fps_), b2(first_), b3(last_), b4(frame_);
  fps_->setValue(c.fps);
  first_->setValue(c.first_frame);
  last_->setValue(c.last_frame);
  frame_->setRange(c.first_frame, c.last_frame);
  frame_->setValue(doc_->current_frame());
  update_status();
}

bool TimelinePanel::loop() const { return loop_->isChecked(); }
void TimelinePanel::set_loop(bool loop) { loop_->setChecked(loop); }

void TimelinePanel::play() {
  if (playing_) return;
  const AnimationClip& c = doc_->clip();
  if (!loop() && doc_->current_frame() >= c.last_frame) doc_->set_current_frame(c.first_frame, false);
  playing_ = true;
  start_frame_ = doc_->current_frame();
  dropped_ = 0;
  shown_ = 0;
  clock_.start();
  // Ticks well inside a frame period; the clock, not the tick count, says which frame is due.
  timer_->start(std::max(1, static_cast<int>(500.0 / c.fps)));
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPause));
  update_status();
  Q_EMIT playbackChanged(true);
}

void TimelinePanel::pause() {
  if (!playing_) return;
  playing_ = false;
  timer_->stop();
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  doc_->pose_current_frame_exactly();  // at rest: the frame exactly as bake() poses it
  update_status();
  Q_EMIT playbackChanged(false);
}

void TimelinePanel::toggle_playback() { playing_ ? pause() : play(); }

void TimelinePanel::tick() {
  const AnimationClip& c = doc_->clip();
  const int count = c.frame_count();
  const double elapsed_s = static_cast<double>(clock_.nsecsElapsed()) * 1e-9;
  const long long due = start_frame_ + static_cast<long long>(std::floor(elapsed_s * c.fps));
  long long frame = due;
  bool stop = false;
  if (frame > c.last_frame) {
    if (loop()) {
      frame = c.first_frame + (frame - c.first_frame) % count;
    } else {
      frame = c.last_frame;
      stop = true;
    }
  }
  const int cur = doc_->current_frame();
  if (frame != cur) {
    // Frames between the one shown and the one due were skipped: posing could not keep up.
    const long long advanced = ((frame - cur) % count + count) % count;
    if (advanced > 1) dropped_ += static_cast<int>(advanced - 1);
    doc_->set_current_frame(static_cast<int>(frame), /*exact=*/false);
    ++shown_;
  }
  if (stop) pause();
}

void TimelinePanel::jump_to_key(bool next) {
  if (auto f = doc_->adjacent_key_frame(next)) {
    doc_->set_current_frame(*f, /*exact=*/true);
  } else {
    Q_EMIT doc_->message(next ? tr("No key after frame %1.").arg(doc_->current_frame())
                              : tr("No key before frame %1.").arg(doc_->current_frame()));
  }
}

void TimelinePanel::update_status() {
  const AnimationClip& c = doc_->clip();
  QString t = tr("frame %1 of %2–%3").arg(doc_->current_frame()).arg(c.first_frame).arg(c.last_frame);
  if (playing_ || dropped_ > 0) t += tr(" · dropped %1 frames").arg(dropped_);
  status_->setText(t);
  Q_EMIT statusText(t);
}

}  // namespace zoo::ui
