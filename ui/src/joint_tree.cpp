#include "zoo/ui/joint_tree.h"

#include <QRegularExpression>

#include <QDropEvent>
#include <QHeaderView>
#include <QMenu>
#include <QStandardItemModel>
#include <QTreeView>

#include "zoo/ui/document.h"

namespace zoo::ui {
namespace {
constexpr int kJointRole = Qt::UserRole + 1;
}

JointTreePanel::JointTreePanel(Document* doc, QWidget* parent)
    : QDockWidget(tr("Skeleton"), parent), doc_(doc), view_(new QTreeView(this)), model_(new QStandardItemModel(this)) {
  setObjectName(QStringLiteral("JointTreePanel"));
  model_->setHorizontalHeaderLabels({tr("Joint"), tr("Control point")});
  view_->setModel(model_);
  view_->setSelectionMode(QAbstractItemView::SingleSelection);
  view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  view_->setUniformRowHeights(true);
  view_->setAlternatingRowColors(true);
  view_->setContextMenuPolicy(Qt::CustomContextMenu);
  // Animal skeletons are deep (pelvis → spine → chest → neck → head → ear: ten levels and more): a narrow
  // indent, and the name column as wide as its longest name (a horizontal scroll bar rather than "…").
  view_->setIndentation(12);
  view_->header()->setStretchLastSection(true);
  view_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  view_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  view_->setFocusPolicy(Qt::ClickFocus);  // letters stay the viewport's keys unless the tree is clicked
  setWidget(view_);
  // Drag a joint's row onto another row to reparent it (the drop is handled in eventFilter).
  view_->setDragEnabled(true);
  view_->setAcceptDrops(true);
  view_->setDropIndicatorShown(true);
  view_->setDragDropMode(QAbstractItemView::DragDrop);
  view_->setDefaultDropAction(Qt::MoveAction);
  view_->viewport()->installEventFilter(this);

  connect(view_->selectionModel(), &QItemSelectionModel::selectionChanged, this, [this] { on_view_selection(); });
  connect(view_, &QWidget::customContextMenuRequested, this, &JointTreePanel::show_context_menu);
  connect(doc_, &Document::changed, this, [this](const DocumentChange& c) {
    if (c.any(DocumentChange::Reset | DocumentChange::Skeleton)) rebuild();
    if (c.any(DocumentChange::Handles | DocumentChange::Clip)) refresh_handles();
  });
  connect(doc_, &Document::selectionChanged, this, &JointTreePanel::on_document_selection);
  rebuild();
}

bool JointTreePanel::drop_joint_on(int joint, int new_parent) { return doc_->set_joint_parent(joint, new_parent); }

bool JointTreePanel::eventFilter(QObject* watched, QEvent* event) {
  if (watched == view_->viewport()) {
    if (event->type() == QEvent::MouseButtonPress) drag_joint_ = -1;
    if (event->type() == QEvent::DragEnter) drag_joint_ = current_joint();
    if (event->type() == QEvent::Drop) {
      auto* e = static_cast<QDropEvent*>(event);
      const QModelIndex at = view_->indexAt(e->position().toPoint());
      const int target = at.isValid() ? at.siblingAtColumn(0).data(kJointRole).toInt() : -1;
      const int dragged = drag_joint_ >= 0 ? drag_joint_ : current_joint();
      drag_joint_ = -1;
      // Never let the model move rows itself: the document decides, the tree is rebuilt from it.
      e->setDropAction(Qt::IgnoreAction);
      e->accept();
      if (dragged >= 0 && target != dragged) drop_joint_on(dragged, target);
      return true;
    }
  }
  return QDockWidget::eventFilter(watched, event);
}

QStandardItem* JointTreePanel::item_of_joint(int j) const {
  return (j >= 0 && j < static_cast<int>(items_.size())) ? items_[j] : nullptr;
}

int JointTreePanel::current_joint() const {
  const QModelIndexList rows = view_->selectionModel()->selectedRows(0);
  if (rows.isEmpty()) return -1;
  return rows.front().data(kJointRole).toInt();
}

void JointTreePanel::rebuild() {
  syncing_ = true;
  model_->removeRows(0, model_->rowCount());
  items_.clear();
  handle_items_.clear();
  if (doc_->has_skeleton()) {
    const Skeleton& s = doc_->skeleton();
    items_.assign(s.joint_count(), nullptr);
    handle_items_.assign(s.joint_count(), nullptr);
    for (int j : s.topological_order()) {  // parents first, so each parent item exists
      auto* name = new QStandardItem(QString::fromStdString(s.joint(j).name));
      name->setData(j, kJointRole);
      const Vec3& p = s.joint(j).position;
      name->setToolTip(tr("joint %1 '%2' at (%3, %4, %5)")
                           .arg(j)
                           .arg(name->text())
                           .arg(p.x(), 0, 'g', 4)
                           .arg(p.y(), 0, 'g', 4)
                           .arg(p.z(), 0, 'g', 4));
      auto* handle = new QStandardItem();
      handle->setData(j, kJointRole);
      items_[j] = name;
      handle_items_[j] = handle;
      const int parent = s.joint(j).parent;
      if (parent < 0)
        model_->appendRow({name, handle});
      else
        items_[parent]->appendRow({name, handle});
    }
    view_->expandAll();
    setWindowTitle(tr("Skeleton — %n joint(s)", nullptr, s.joint_count()));
  } else {
    setWindowTitle(tr("Skeleton"));
  }
  syncing_ = false;
  refresh_handles();
  on_document_selection(doc_->selected_joint());
}

void JointTreePanel::refresh_handles() {
  for (int j = 0; j < static_cast<int>(handle_items_.size()); ++j) {
    // ● control point, ↻ rotated (a rotation handle), ◆ animated (the clip has a track for it).
    const bool h = doc_->is_handle(j), r = doc_->has_rotation(j), a = doc_->track_of_joint(j) >= 0;
    QStringList marks;
    if (h) marks << QStringLiteral("●");
    if (r) marks << QStringLiteral("↻");
    if (a) marks << QStringLiteral("◆");
    handle_items_[j]->setText(marks.join(QLatin1Char(' ')));
    handle_items_[j]->setToolTip(
        QStringList{h ? tr("control point") : QString(), r ? tr("rotated") : QString(), a ? tr("animated") : QString()}
            .filter(QRegularExpression(QStringLiteral(".")))
            .join(QStringLiteral(", ")));
    handle_items_[j]->setForeground(QColor(255, 120, 30));
    QFont f = items_[j]->font();
    f.setBold(h);
    items_[j]->setFont(f);
  }
}

void JointTreePanel::on_document_selection(int joint) {
  if (current_joint() == joint) return;
  syncing_ = true;
  if (QStandardItem* it = item_of_joint(joint)) {
    const QModelIndex idx = it->index();
    view_->selectionModel()->setCurrentIndex(idx, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    view_->scrollTo(idx);
  } else {
    view_->selectionModel()->clearSelection();
  }
  syncing_ = false;
}

void JointTreePanel::on_view_selection() {
  if (syncing_) return;
  doc_->set_selected_joint(current_joint());
}

void JointTreePanel::show_context_menu(const QPoint& pos) {
  const QModelIndex idx = view_->indexAt(pos);
  if (!idx.isValid()) return;
  const int j = idx.data(kJointRole).toInt();
  doc_->set_selected_joint(j);
  QMenu menu(this);
  QAction* add = menu.addAction(tr("Make control point\tC"), this, [this, j] { doc_->add_handle(j); });
  QAction* remove = menu.addAction(tr("Remove control point\tR"), this, [this, j] { doc_->remove_handle(j); });
  add->setEnabled(!doc_->is_handle(j));
  remove->setEnabled(doc_->is_handle(j));
  menu.exec(view_->viewport()->mapToGlobal(pos));
}

}  // namespace zoo::ui
