#pragma once
// The joint tree panel: the skeleton's hierarchy in a QTreeView (a dock), in sync with the viewport's
// selection through the Document only (selecting a row selects the joint; a click in the viewport selects
// the row). A second column marks the control points (handles); its context menu adds / removes them.
#include <QDockWidget>
#include <vector>

class QStandardItem;
class QStandardItemModel;
class QTreeView;
class QItemSelection;

namespace zoo::ui {

class Document;

class JointTreePanel : public QDockWidget {
  Q_OBJECT

 public:
  explicit JointTreePanel(Document* doc, QWidget* parent = nullptr);

  QTreeView* view() const { return view_; }
  QStandardItemModel* model() const { return model_; }
  /// Row item of joint j (column 0), nullptr if none.
  QStandardItem* item_of_joint(int j) const;
  /// Joint of the current row, -1 if none.
  int current_joint() const;
  /// Reparenting by drag & drop: dropping the row of joint `joint` onto the row of `new_parent`
  /// asks the document to reparent it (one undo step; a cycle or a second root is refused with a message).
  /// The tree itself is never rearranged by the drop: it is rebuilt from the document.
  bool drop_joint_on(int joint, int new_parent);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void rebuild();
  void refresh_handles();
  void on_document_selection(int joint);
  void on_view_selection();
  void show_context_menu(const QPoint& pos);

  Document* doc_;
  QTreeView* view_;
  QStandardItemModel* model_;
  std::vector<QStandardItem*> items_;         // joint → name item
  std::vector<QStandardItem*> handle_items_;  // joint → "control point" item
  bool syncing_ = false;
  int drag_joint_ = -1;  // row being dragged
};

}  // namespace zoo::ui
