#pragma once
// Skeleton ▸ Automatic Skeleton: runs zoo::auto_skeleton (curve skeleton, body plan, named joints; seconds on
// a big mesh) off the GUI thread on a copy of the mesh, with a non-modal progress dialog and Cancel; the
// result replaces the skeleton as one undo step, ready to correct by hand. Also says, after every skeleton
// change, which joints and bones lie outside the mesh (Document::skeleton_fit).
#include <QObject>

class QAction;
class QProgressDialog;
class QWidget;

namespace zoo::ui {

class BackgroundJob;
class Document;
class Viewport;

class SkeletonController : public QObject {
  Q_OBJECT

 public:
  /// `auto_action` is disabled while a job runs; `window` parents the progress dialog.
  SkeletonController(Document* doc, Viewport* view, QWidget* window, QAction* auto_action);

  /// Starts the automatic skeleton of the document's mesh (false, with a status text, without a mesh or
  /// while one runs).
  bool start_auto_skeleton();
  BackgroundJob* job() const { return job_; }

 Q_SIGNALS:
  void statusText(const QString& text, int timeout_ms);

 private:
  void on_ended();

  Document* doc_;
  Viewport* view_;
  QWidget* window_;
  QAction* auto_action_;
  BackgroundJob* job_;
  QProgressDialog* progress_ = nullptr;
  unsigned long long mesh_generation_ = 0;  // the mesh the running job works on
};

}  // namespace zoo::ui
