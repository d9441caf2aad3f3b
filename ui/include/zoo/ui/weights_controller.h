#pragma once
// The Weights menu and File ▸ Import / Export Weights: zoo/weight_tools.h on the document's weights, each one
// undo step (Document::apply_weight_tool), and the Weight Paint panel's dock. Recompute Bone Heat (seconds on
// a big mesh) runs off the GUI thread (BackgroundJob) with a progress dialog and Cancel; the other tools take
// tens of milliseconds on the 55k bear and run at once.
//
// Parameters: K (Limit Total), ε (Clean), the smoothing steps come from the Weight Paint panel; the "selected
// bone" is Document::heat_bone() (with the brush's X-mirror on, Recompute also takes its twin); Mirror All copies
// from the side the selected joint is on (the symmetry plane's normal side when it is on the plane or none).
#include <QObject>
#include <QString>
#include <cstdint>

class QAction;
class QDockWidget;
class QLabel;
class QMainWindow;
class QProgressDialog;

namespace zoo::ui {

class BackgroundJob;
class Document;
class Viewport;
class WeightPaintPanel;

class WeightsController : public QObject {
  Q_OBJECT

 public:
  /// Connects the Weights menu's actions of `window` (found by object name), docks the panel on the right
  /// and puts the brush's read-out in the status bar.
  WeightsController(Document* doc, Viewport* view, QMainWindow* window);

  bool normalize_all();
  bool limit_total(int influences);
  bool clean(double epsilon);
  bool smooth_selected(int iterations = 4, double factor = 0.5);
  bool mirror_all();
  /// Starts bone heat for the selected bone(s) in the background (false with a status text when it cannot).
  bool recompute_selected();
  /// attachment.out (errors → the status text and false; the document is unchanged then).
  bool import_attachment(const QString& path);
  bool export_attachment(const QString& path);

  WeightPaintPanel* panel() const { return panel_; }
  QDockWidget* dock() const { return dock_; }
  BackgroundJob* job() const { return job_; }
  /// The status bar's brush read-out (the weight under the cursor).
  QLabel* brush_label() const { return brush_label_; }

 Q_SIGNALS:
  void statusText(const QString& text, int timeout_ms);

 private:
  bool ready(const QString& what, bool need_bone);
  void sync();
  void on_job_ended();
  QString bone_name(int bone) const;

  Document* doc_;
  Viewport* view_;
  QMainWindow* window_;
  WeightPaintPanel* panel_ = nullptr;
  QDockWidget* dock_ = nullptr;
  QLabel* brush_label_ = nullptr;
  BackgroundJob* job_ = nullptr;
  QProgressDialog* progress_ = nullptr;
  std::uint64_t job_rig_ = 0, job_weights_ = 0;
  QString job_text_;
};

}  // namespace zoo::ui
