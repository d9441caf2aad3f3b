#include "zoo/ui/main_window.h"

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFile>
#include <QFileInfo>
#include <QHeaderView>
#include <QImageReader>
#include <QInputDialog>
#include <QLineEdit>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMimeData>
#include <QPainter>
#include <QPainterPath>
#include <QProgressBar>
#include <QProgressDialog>
#include <QSettings>
#include <QStandardPaths>
#include <QTimer>
#include <QDir>
#include <QStatusBar>
#include <QStyle>
#include <QTableWidget>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include "zoo/error.h"
#include "zoo/export_project.h"
#include "zoo/version.h"
#include "zoo/mesh_io.h"
#include "zoo/ui/app_icon.h"
#include "zoo/ui/document.h"
#include "zoo/ui/export_dialog.h"
#include "zoo/ui/joint_tree.h"
#include "zoo/ui/timeline.h"
#include "zoo/ui/key_bindings.h"
#include "zoo/ui/pseudo_mesh_panel.h"
#include "zoo/ui/rig_builder.h"
#include "zoo/ui/rig_pose_engine.h"
#include "zoo/ui/viewport.h"

namespace zoo::ui {
namespace {

constexpr int kMaxRecent = 10;

QSettings settings() { return QSettings(QStringLiteral("ZooWorld"), QStringLiteral("ZooWorld")); }

bool is_skeleton_file(const QString& path) {
  const QString ext = QFileInfo(path).suffix().toLower();
  return ext == QLatin1String("txt") || ext == QLatin1String("out") || ext == QLatin1String("skel");
}

bool is_mesh_file(const QString& path) {
  return can_read_mesh_extension(QFileInfo(path).suffix().toLower().toStdString());
}

QString mesh_filter() {
  return QObject::tr("Meshes (*.off *.obj *.ply *.stl *.om *.fbx *.gltf *.glb *.dae *.3ds *.blend *.x);;All files (*)");
}

QString skeleton_filter() {
  return QObject::tr("Skeletons (*.txt *.out *.skel);;All files (*)");
}

bool is_project_file(const QString& path) { return QFileInfo(path).suffix().toLower() == QLatin1String("zoo"); }

QString open_filter() {
  return QObject::tr("Projects and meshes (*.zoo *.off *.obj *.ply *.stl *.om *.fbx *.gltf *.glb *.dae *.3ds *.blend *.x);;"
                     "ZooWorld projects (*.zoo);;All files (*)");
}

/// The autosave file (one per user; the editor offers it back at start-up if it was not closed cleanly).
QString recovery_path() {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  QDir().mkpath(dir);
  return dir + QStringLiteral("/recovery.zoo");
}

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), doc_(new Document(this)), viewport_(new Viewport(doc_, this)),
      joints_(new JointTreePanel(doc_, this)), rig_builder_(new RigBuilder(this)),
      export_runner_(new ExportRunner(this)) {
  init_resources();
  setObjectName(QStringLiteral("MainWindow"));
  setWindowIcon(app_icon());
  setCentralWidget(viewport_);
  addDockWidget(Qt::RightDockWidgetArea, joints_);
  // The timeline in a bottom dock (object names: the dock layout persists in window/state).
  timeline_ = new TimelinePanel(doc_, this);
  timeline_dock_ = new QDockWidget(tr("Timeline"), this);
  timeline_dock_->setObjectName(QStringLiteral("TimelineDock"));
  timeline_dock_->setWidget(timeline_);
  addDockWidget(Qt::BottomDockWidgetArea, timeline_dock_);
  connect(timeline_, &TimelinePanel::statusText, this, [this](const QString& text) {
    if (timeline_->is_playing() || timeline_->dropped_frames() > 0) statusBar()->showMessage(text, 3000);
  });
  pseudo_panel_ = new PseudoMeshPanel(doc_, this);
  addDockWidget(Qt::RightDockWidgetArea, pseudo_panel_);
  setAcceptDrops(true);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);

  create_actions();
  create_menus();
  create_toolbar();
  create_status_bar();

  connect(doc_, &Document::modifiedChanged, this, [this] { update_title(); });
  connect(doc_, &Document::documentReset, this, [this] {
    update_title();
    update_mesh_info();
  });
  connect(doc_, &Document::skeletonChanged, this, [this] {
    update_mesh_info();
    // While a joint is dragged in edit mode the rig waits for the end of the drag (skeletonDragFinished).
    if (!doc_->skeleton_drag_active()) build_rig();
  });
  connect(doc_, &Document::skeletonDragFinished, this, [this] { build_rig(); });
  connect(doc_, &Document::pseudoEditsChanged, this, [this] { refresh_pseudo_mesh(); });
  connect(doc_, &Document::editModeChanged, this, [this] { sync_from_document(); });
  connect(doc_, &Document::snapToVolumeChanged, this, [this] { sync_from_document(); });
  connect(rig_builder_, &RigBuilder::progress, this, &MainWindow::on_rig_progress);
  connect(rig_builder_, &RigBuilder::finished, this, [this](std::shared_ptr<Rig> rig, double seconds) {
    // Installed only if it still fits the document (a newer edit starts a newer build anyway).
    // A custom engine somebody installed (a test, a plug-in) is left alone.
    if (!rig || !doc_->has_skeleton() || !rig_fits(*rig, doc_->mesh(), doc_->skeleton()) ||
        !dynamic_cast<const RigPoseEngine*>(&doc_->pose_engine())) {
      on_rig_stopped(QString());
      return;
    }
    doc_->set_pose_engine(std::make_unique<RigPoseEngine>(std::move(rig)));
    on_rig_finished(seconds);
  });
  connect(rig_builder_, &RigBuilder::failed, this, [this](const QString& text) {
    on_rig_stopped(tr("Rig not built: %1 — dragging moves only the control points").arg(text));
  });
  connect(rig_builder_, &RigBuilder::cancelled, this, [this] {
    on_rig_stopped(tr("Rig building cancelled — dragging moves only the control points (Edit ▸ Rebuild Rig)"));
  });
  connect(doc_, &Document::handlesChanged, this, [this] { update_mesh_info(); });
  connect(export_runner_, &ExportRunner::progress, this, [this](double f, const QString& stage) {
    if (!export_progress_) return;
    export_progress_->setValue(static_cast<int>(f * 100));
    export_progress_->setLabelText(tr("Exporting: %1").arg(stage));
  });
  connect(export_runner_, &ExportRunner::finished, this, [this] {
    on_export_ended();
    const ExportReport& r = export_runner_->last_report();
    const QString first = QString::fromStdString(r.files.empty() ? std::string() : r.files.front());
    QString where = QDir::toNativeSeparators(first);
    if (r.files.size() > 2)  // a sequence
      where = tr("%1 … %2").arg(where, QFileInfo(QString::fromStdString(r.files.back())).fileName());
    const QString frames = r.frame_count == 1 ? tr("1 frame") : tr("%1 frames").arg(r.frame_count);
    QString text = tr("Exported %1 (%2 to %3) to %4").arg(frames).arg(r.first_frame).arg(r.last_frame).arg(where);
    if (r.weights_recomputed) text += tr(" — skin weights recomputed: %1").arg(QString::fromStdString(r.stale_reason));
    statusBar()->showMessage(text, 15000);
  });
  connect(export_runner_, &ExportRunner::failed, this, [this](const QString& text) {
    on_export_ended();
    show_error(tr("Export failed"), tr("The animation was not exported (no file was written):\n%1").arg(text));
  });
  connect(export_runner_, &ExportRunner::cancelled, this, [this] {
    on_export_ended();
    statusBar()->showMessage(tr("Export cancelled — no file was written"), 8000);
  });
  connect(doc_, &Document::displayChanged, this, [this] { sync_from_document(); });
  connect(doc_, &Document::mouseModeChanged, this, [this] { sync_from_document(); });
  connect(doc_, &Document::axisChanged, this, [this] { sync_from_document(); });
  connect(doc_, &Document::upAxisChanged, this, [this] { sync_from_document(); });
  connect(doc_, &Document::selectionChanged, this, [this] { sync_from_document(); });
  connect(doc_, &Document::handlesChanged, this, [this] { sync_from_document(); });
  connect(doc_, &Document::message, this, [this](const QString& text) { statusBar()->showMessage(text, 5000); });
  connect(viewport_, &Viewport::dragStats, this, [this](double solve_ms, double fps) {
    const FrameStats& s = viewport_->frame_stats();
    QString text = tr("solve %1 ms · upload %2 ms · %3 fps")
                       .arg(solve_ms, 0, 'f', 2)
                       .arg(s.upload_ms, 0, 'f', 2)
                       .arg(fps, 0, 'f', 0);
    if (const auto* rig = dynamic_cast<const RigPoseEngine*>(&doc_->pose_engine()); rig && rig->has_rig()) {
      const zoo::PoseStats& r = rig->last_rig_stats();
      text += tr(" (ARAP %1 · fit %2 · skin %3 ms)").arg(r.arap_ms, 0, 'f', 2).arg(r.fit_ms, 0, 'f', 2).arg(r.skin_ms, 0, 'f', 2);
    }
    stats_label_->setText(text);
  });
  connect(viewport_, &Viewport::dragFinished, this, [this] {
    if (!stats_label_->text().isEmpty() && !stats_label_->text().startsWith(tr("last drag")))
      stats_label_->setText(tr("last drag: %1").arg(stats_label_->text()));
  });
  connect(viewport_, &Viewport::hoveredJointChanged, this, [this](int j) {
    if (j < 0 || !doc_->has_skeleton()) return;
    statusBar()->showMessage(tr("joint '%1'%2")
                                 .arg(QString::fromStdString(doc_->skeleton().joint(j).name),
                                      doc_->is_handle(j) ? tr(" (control point)") : QString()),
                             3000);
  });

  connect(doc_, &Document::projectPathChanged, this, [this] { update_title(); });
  autosave_timer_ = new QTimer(this);
  autosave_timer_->setObjectName(QStringLiteral("autosaveTimer"));
  autosave_timer_->setInterval(60 * 1000);
  connect(autosave_timer_, &QTimer::timeout, this, [this] { autosave(); });
  autosave_timer_->start();

  read_settings();
  sync_from_document();
  update_title();
  update_mesh_info();
}

MainWindow::~MainWindow() = default;

QAction* MainWindow::action(const QString& object_name) const { return findChild<QAction*>(object_name); }

void MainWindow::set_error_handler(std::function<void(const QString&, const QString&)> handler) {
  error_handler_ = std::move(handler);
}

void MainWindow::set_unsaved_changes_handler(std::function<QMessageBox::StandardButton(const QString&)> handler) {
  unsaved_handler_ = std::move(handler);
}

void MainWindow::show_error(const QString& title, const QString& text) {
  if (error_handler_) {
    error_handler_(title, text);
    return;
  }
  QMessageBox::critical(this, title, text);
}

// ---- actions ---------------------------------------------------------------------------------------------

void MainWindow::create_actions() {
  auto make = [this](const char* name, const QString& text, const QKeySequence& key = {}) {
    auto* a = new QAction(text, this);
    a->setObjectName(QLatin1String(name));
    if (!key.isEmpty()) a->setShortcut(key);
    addAction(a);  // window-wide shortcuts even when the menu bar is hidden
    return a;
  };
  auto key = [this](int k) { return [this, k] { viewport_->handle_key(k); }; };

  QAction* a = make("actionNewFromMesh", tr("&New from Mesh…"), QKeySequence::New);
  a->setIcon(style()->standardIcon(QStyle::SP_FileIcon));
  a->setStatusTip(tr("Start a new document from a mesh file (OFF, OBJ, PLY, STL, glTF, FBX, …)"));
  connect(a, &QAction::triggered, this, &MainWindow::new_from_mesh_dialog);

  a = make("actionOpen", tr("&Open…"), QKeySequence::Open);
  a->setIcon(style()->standardIcon(QStyle::SP_DialogOpenButton));
  a->setStatusTip(tr("Open a project (.zoo) or a mesh"));
  connect(a, &QAction::triggered, this, &MainWindow::open_dialog);

  a = make("actionSave", tr("&Save"), QKeySequence::Save);
  a->setIcon(style()->standardIcon(QStyle::SP_DialogSaveButton));
  a->setStatusTip(tr("Save the project (.zoo: mesh reference, skeleton, pose, cached skin weights)"));
  connect(a, &QAction::triggered, this, [this] { save(); });

  a = make("actionSaveAs", tr("Save &As…"), QKeySequence::SaveAs);
  a->setStatusTip(tr("Save the project under a new name"));
  connect(a, &QAction::triggered, this, [this] { save_as(); });

  a = make("actionImportSkeleton", tr("&Import Skeleton…"), QKeySequence(Qt::CTRL | Qt::Key_I));
  a->setStatusTip(tr("Import a skeleton in the original's text format or Pinocchio's skeleton.out"));
  connect(a, &QAction::triggered, this, &MainWindow::import_skeleton_dialog);

  a = make("actionExport", tr("&Export…"), QKeySequence(Qt::CTRL | Qt::Key_E));
  a->setToolTip(tr("Export the animation: glTF 2.0 (.glb, .gltf), FBX, or an OBJ / PLY sequence"));
  a->setStatusTip(a->toolTip());
  connect(a, &QAction::triggered, this, [this] { export_animation_dialog(); });

  a = make("actionQuit", tr("&Quit"), QKeySequence::Quit);
  a->setMenuRole(QAction::QuitRole);
  connect(a, &QAction::triggered, this, &QWidget::close);

  QAction* undo = doc_->undo_stack()->createUndoAction(this, tr("&Undo"));
  undo->setObjectName(QStringLiteral("actionUndo"));
  undo->setShortcut(QKeySequence::Undo);
  undo->setIcon(style()->standardIcon(QStyle::SP_ArrowBack));
  addAction(undo);
  QAction* redo = doc_->undo_stack()->createRedoAction(this, tr("&Redo"));
  redo->setObjectName(QStringLiteral("actionRedo"));
  redo->setShortcuts({QKeySequence::Redo, QKeySequence(Qt::CTRL | Qt::Key_Y)});
  redo->setIcon(style()->standardIcon(QStyle::SP_ArrowForward));
  addAction(redo);

  a = make("actionAddHandle", tr("Make &Control Point"), QKeySequence(Qt::Key_C));
  a->setStatusTip(tr("Make the selected joint a control point (C)"));
  connect(a, &QAction::triggered, this, key(Qt::Key_C));
  a = make("actionRemoveHandle", tr("&Remove Control Point"), QKeySequence(Qt::Key_R));
  a->setStatusTip(tr("Remove the selected control point (R)"));
  connect(a, &QAction::triggered, this, key(Qt::Key_R));
  a = make("actionClearSelection", tr("Clear Selection / Cancel Drag"), QKeySequence(Qt::Key_Escape));
  connect(a, &QAction::triggered, this, key(Qt::Key_Escape));

  up_group_ = new QActionGroup(this);
  a = make("actionUpY", tr("Y Up"));
  a->setCheckable(true);
  up_group_->addAction(a);
  connect(a, &QAction::triggered, this, [this] { doc_->set_up_axis(UpAxis::Y); });
  a = make("actionUpZ", tr("Z Up"));
  a->setCheckable(true);
  up_group_->addAction(a);
  connect(a, &QAction::triggered, this, [this] { doc_->set_up_axis(UpAxis::Z); });

  auto toggle = [&](const char* name, const QString& text, int k, const QString& tip) {
    QAction* t = make(name, text, k ? QKeySequence(k) : QKeySequence());
    t->setCheckable(true);
    t->setStatusTip(tip);
    t->setToolTip(k ? QStringLiteral("%1 (%2)").arg(tip, QKeySequence(k).toString()) : tip);
    if (k) connect(t, &QAction::triggered, this, key(k));
    return t;
  };
  toggle("actionShowSurface", tr("Show &Surface"), Qt::Key_B, tr("Show / hide the surface mesh"));
  toggle("actionTransparent", tr("&Transparent Surface"), Qt::Key_T, tr("See-through surface"));
  toggle("actionWireframe", tr("&Wireframe"), Qt::Key_W, tr("Triangle edges over the surface"));
  toggle("actionShowSkeleton", tr("S&keleton"), Qt::Key_K, tr("Show / hide the skeleton"));
  toggle("actionShowGrid", tr("&Ground Grid"), Qt::Key_G, tr("Show / hide the ground grid"));
  toggle("actionHeatMap", tr("&Heat Map of the Selected Bone"), Qt::Key_H,
         tr("Colour the surface by the skin weights of the selected joint's bone (blue 0 → red 1)"));
  toggle("actionShowPseudoMesh", tr("&Pseudo Mesh"), Qt::Key_P,
         tr("Show the rig's posed pseudo mesh (the boxes ARAP deforms) as a wireframe"));
  a = toggle("actionSkeletonInFront", tr("Skeleton &in Front"), 0,
             tr("Draw the parts of the skeleton hidden by the surface faded on top"));
  connect(a, &QAction::triggered, this, [this](bool on) {
    DisplaySettings d = doc_->display();
    d.skeleton_in_front = on;
    doc_->set_display(d);
  });

  mode_group_ = new QActionGroup(this);
  a = make("actionModeCamera", tr("Camera"));
  a->setCheckable(true);
  a->setToolTip(tr("Mouse moves the camera (M switches)"));
  mode_group_->addAction(a);
  connect(a, &QAction::triggered, this, [this] { doc_->set_mouse_mode(MouseMode::Camera); });
  a = make("actionModePoint", tr("Point"));
  a->setCheckable(true);
  a->setToolTip(tr("Mouse moves the control point under the cursor (M switches)"));
  mode_group_->addAction(a);
  connect(a, &QAction::triggered, this, [this] { doc_->set_mouse_mode(MouseMode::Point); });
  a = make("actionToggleMode", tr("Switch &Mouse Mode"), QKeySequence(Qt::Key_M));
  connect(a, &QAction::triggered, this, key(Qt::Key_M));

  axis_group_ = new QActionGroup(this);
  a = make("actionAxisFree", tr("Free"));
  a->setCheckable(true);
  a->setToolTip(tr("Free drag in the view plane (press the active axis key again)"));
  axis_group_->addAction(a);
  connect(a, &QAction::triggered, this, [this] { doc_->set_axis(Axis::None); });
  for (auto [name, text, k] : {std::tuple{"actionAxisX", "X", Qt::Key_X}, std::tuple{"actionAxisY", "Y", Qt::Key_Y},
                               std::tuple{"actionAxisZ", "Z", Qt::Key_Z}}) {
    a = make(name, QString::fromLatin1(text), QKeySequence(k));
    a->setCheckable(true);
    a->setToolTip(tr("Constrain point movement to the %1 axis (%1; again: free)").arg(QLatin1String(text)));
    axis_group_->addAction(a);
    connect(a, &QAction::triggered, this, key(k));
  }

  a = make("actionFrameAll", tr("&Frame All"), QKeySequence(Qt::Key_F));
  a->setStatusTip(tr("Fit the whole model in the view (F)"));
  connect(a, &QAction::triggered, this, key(Qt::Key_F));

  a = make("actionExtrudeJoint", tr("Add &Child Joint"), QKeySequence(Qt::Key_E));
  a->setStatusTip(tr("Extrude a child joint from the selected joint (the rig is rebuilt in the background)"));
  connect(a, &QAction::triggered, this, key(Qt::Key_E));
  a = make("actionDeleteJoint", tr("&Delete Joint"), QKeySequence(Qt::Key_Delete));
  a->setStatusTip(tr("Delete the selected joint; its children go to its parent"));
  connect(a, &QAction::triggered, this, key(Qt::Key_Delete));
  a = make("actionRenameJoint", tr("Re&name Joint…"), QKeySequence(Qt::Key_F2));
  a->setStatusTip(tr("Rename the selected joint"));
  connect(a, &QAction::triggered, this, [this] {
    const int j = doc_->selected_joint();
    if (j < 0 || !doc_->has_skeleton()) return;
    bool ok = false;
    const QString name = QInputDialog::getText(this, tr("Rename Joint"), tr("New name:"), QLineEdit::Normal,
                                               QString::fromStdString(doc_->skeleton().joint(j).name), &ok);
    if (ok) doc_->rename_joint(j, name);
  });

  // ---- skeleton edit mode / pseudo-mesh editing (issue 4, deliverables 5 and 6) ----
  a = make("actionEditMode", tr("Skeleton &Edit Mode"), QKeySequence(Qt::Key_Tab));
  a->setCheckable(true);
  a->setIconText(tr("Edit"));
  a->setToolTip(tr("Edit mode (Tab): dragging a joint moves its rest position (snap to volume); with the pseudo "
                   "mesh shown (P), dragging a pseudo vertex moves it by hand"));
  a->setStatusTip(a->toolTip());
  connect(a, &QAction::triggered, this, [this](bool on) { doc_->set_edit_mode(on); });
  a = make("actionSnapToVolume", tr("S&nap Joints to Volume"));
  a->setCheckable(true);
  a->setIconText(tr("Snap"));
  a->setToolTip(tr("A moved joint lands midway between the front and back surface under the cursor (hold Shift "
                   "while dragging to place it freely in the view plane)"));
  a->setStatusTip(a->toolTip());
  connect(a, &QAction::triggered, this, [this](bool on) { doc_->set_snap_to_volume(on); });
  a = make("actionSetParent", tr("Set &Parent…"));
  a->setStatusTip(tr("Choose a new parent for the selected joint (or drag it onto another joint in the joint tree)"));
  connect(a, &QAction::triggered, this, &MainWindow::set_parent_dialog);
  a = make("actionExportSkeleton", tr("E&xport Skeleton…"));
  a->setStatusTip(tr("Write the skeleton in the original's text format"));
  connect(a, &QAction::triggered, this, &MainWindow::export_skeleton_dialog);

  a = make("actionRebuildRig", tr("Re&build Rig"));
  a->setStatusTip(tr("Build the pseudo mesh and the skin weights again, in the background"));
  connect(a, &QAction::triggered, this, [this] { build_rig(true); });

  a = make("actionShortcuts", tr("&Keyboard Shortcuts"), QKeySequence::HelpContents);
  connect(a, &QAction::triggered, this, &MainWindow::show_shortcuts);
  a = make("actionAbout", tr("&About ZooWorld"));
  a->setMenuRole(QAction::AboutRole);
  connect(a, &QAction::triggered, this, &MainWindow::show_about);
}

void MainWindow::create_menus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->setToolTipsVisible(true);
  file->addAction(action("actionNewFromMesh"));
  file->addAction(action("actionOpen"));
  recent_menu_ = file->addMenu(tr("Open &Recent"));
  recent_menu_->setObjectName(QStringLiteral("menuRecent"));
  file->addSeparator();
  file->addAction(action("actionSave"));
  file->addAction(action("actionSaveAs"));
  file->addSeparator();
  file->addAction(action("actionImportSkeleton"));
  file->addAction(action("actionExportSkeleton"));
  file->addAction(action("actionExport"));
  file->addSeparator();
  file->addAction(action("actionQuit"));

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addAction(action("actionUndo"));
  edit->addAction(action("actionRedo"));
  edit->addSeparator();
  edit->addAction(action("actionAddHandle"));
  edit->addAction(action("actionRemoveHandle"));
  edit->addAction(action("actionClearSelection"));
  edit->addSeparator();
  edit->addAction(action("actionExtrudeJoint"));
  edit->addAction(action("actionDeleteJoint"));
  edit->addAction(action("actionRenameJoint"));
  edit->addAction(action("actionSetParent"));
  edit->addAction(action("actionRebuildRig"));
  edit->addSeparator();
  edit->addAction(action("actionEditMode"));
  edit->addAction(action("actionSnapToVolume"));
  edit->addSeparator();
  QMenu* up = edit->addMenu(tr("&Up Axis"));
  up->addAction(action("actionUpY"));
  up->addAction(action("actionUpZ"));

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->setToolTipsVisible(true);
  for (const char* n : {"actionShowSurface", "actionTransparent", "actionWireframe", "actionShowSkeleton",
                        "actionShowGrid", "actionSkeletonInFront", "actionHeatMap", "actionShowPseudoMesh"})
    view->addAction(action(QLatin1String(n)));
  view->addSeparator();
  QMenu* mode = view->addMenu(tr("&Mouse Mode"));
  mode->addAction(action("actionModeCamera"));
  mode->addAction(action("actionModePoint"));
  mode->addSeparator();
  mode->addAction(action("actionToggleMode"));
  QMenu* axis = view->addMenu(tr("Movement &Axis"));
  for (const char* n : {"actionAxisFree", "actionAxisX", "actionAxisY", "actionAxisZ"})
    axis->addAction(action(QLatin1String(n)));
  view->addSeparator();
  view->addAction(action("actionFrameAll"));
  view->addSeparator();
  QAction* dock = joints_->toggleViewAction();
  dock->setText(tr("Skeleton &Panel"));
  view->addAction(dock);
  dock = timeline_dock_->toggleViewAction();
  dock->setText(tr("&Timeline"));
  view->addAction(dock);

  // The timeline's window-wide keys, also here so they work while its dock is hidden (Edit ▸ Animation).
  QMenu* anim = edit->addMenu(tr("&Animation"));
  anim->setObjectName(QStringLiteral("menuAnimation"));
  for (const char* n : {"actionPlayPause", "actionInsertKey", "actionInsertKeyAll", "actionPreviousKey", "actionNextKey"})
    if (auto* a = timeline_->findChild<QAction*>(QLatin1String(n))) {
      anim->addAction(a);
      addAction(a);
    }
  view->addAction(pseudo_panel_->toggleViewAction());

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(action("actionShortcuts"));
  help->addAction(action("actionAbout"));
}

void MainWindow::create_toolbar() {
  QToolBar* tb = addToolBar(tr("Main"));
  tb->setObjectName(QStringLiteral("MainToolBar"));
  tb->setMovable(false);
  tb->setToolButtonStyle(Qt::ToolButtonFollowStyle);
  tb->addAction(action("actionNewFromMesh"));
  tb->addAction(action("actionOpen"));
  tb->addAction(action("actionSave"));
  tb->addSeparator();
  tb->addAction(action("actionUndo"));
  tb->addAction(action("actionRedo"));
  tb->addSeparator();
  auto* mode = new QLabel(tr(" Mouse: "), tb);
  tb->addWidget(mode);
  tb->addAction(action("actionModeCamera"));
  tb->addAction(action("actionModePoint"));
  tb->addSeparator();
  tb->addWidget(new QLabel(tr(" Axis: "), tb));
  for (const char* n : {"actionAxisFree", "actionAxisX", "actionAxisY", "actionAxisZ"}) tb->addAction(action(QLatin1String(n)));
  tb->addSeparator();
  tb->addAction(action("actionEditMode"));
  tb->addAction(action("actionSnapToVolume"));
  tb->addSeparator();
  QAction* s = action("actionShowSurface");
  s->setIconText(tr("Surface"));
  tb->addAction(s);
  action("actionTransparent")->setIconText(tr("Transparent"));
  tb->addAction(action("actionTransparent"));
  action("actionWireframe")->setIconText(tr("Wire"));
  tb->addAction(action("actionWireframe"));
  action("actionShowSkeleton")->setIconText(tr("Skeleton"));
  tb->addAction(action("actionShowSkeleton"));
  tb->addSeparator();
  action("actionFrameAll")->setIconText(tr("Frame"));
  tb->addAction(action("actionFrameAll"));
}

void MainWindow::create_status_bar() {
  stats_label_ = new QLabel(this);
  stats_label_->setObjectName(QStringLiteral("statsLabel"));
  info_label_ = new QLabel(this);
  info_label_->setObjectName(QStringLiteral("infoLabel"));
  mode_label_ = new QLabel(this);
  mode_label_->setObjectName(QStringLiteral("modeLabel"));
  axis_label_ = new QLabel(this);
  axis_label_->setObjectName(QStringLiteral("axisLabel"));
  rig_progress_ = new QProgressBar(this);
  rig_progress_->setObjectName(QStringLiteral("rigProgress"));
  rig_progress_->setRange(0, 100);
  rig_progress_->setMaximumWidth(220);
  rig_progress_->setFormat(tr("rig %p%"));
  rig_progress_->setToolTip(tr("Building the rig (pseudo mesh and bone-heat skin weights) in the background"));
  rig_progress_->hide();
  rig_cancel_ = new QToolButton(this);
  rig_cancel_->setObjectName(QStringLiteral("rigCancel"));
  rig_cancel_->setText(tr("Cancel"));
  rig_cancel_->setToolTip(tr("Stop building the rig"));
  rig_cancel_->hide();
  connect(rig_cancel_, &QToolButton::clicked, rig_builder_, &RigBuilder::cancel);
  statusBar()->addPermanentWidget(rig_progress_);
  statusBar()->addPermanentWidget(rig_cancel_);
  edit_label_ = new QLabel(this);
  edit_label_->setObjectName(QStringLiteral("editLabel"));
  for (QLabel* l : {stats_label_, info_label_, edit_label_, mode_label_, axis_label_}) {
    l->setContentsMargins(6, 0, 6, 0);
    statusBar()->addPermanentWidget(l);
  }
  statusBar()->showMessage(tr("Open a mesh (Ctrl+O) or drop one on the window. F1 lists the keys."));
}

// ---- document → widgets ----------------------------------------------------------------------------------

void MainWindow::sync_from_document() {
  const DisplaySettings& d = doc_->display();
  action("actionShowSurface")->setChecked(d.show_surface);
  action("actionTransparent")->setChecked(d.transparent);
  action("actionWireframe")->setChecked(d.wireframe);
  action("actionShowSkeleton")->setChecked(d.show_skeleton);
  action("actionShowGrid")->setChecked(d.show_grid);
  action("actionHeatMap")->setChecked(d.heat_map);
  action("actionShowPseudoMesh")->setChecked(d.show_pseudo_mesh);
  action("actionSkeletonInFront")->setChecked(d.skeleton_in_front);
  const bool camera = doc_->mouse_mode() == MouseMode::Camera;
  action(camera ? "actionModeCamera" : "actionModePoint")->setChecked(true);
  const char* axis_names[] = {"actionAxisFree", "actionAxisX", "actionAxisY", "actionAxisZ"};
  action(QLatin1String(axis_names[static_cast<int>(doc_->axis())]))->setChecked(true);
  action(doc_->up_axis() == UpAxis::Y ? "actionUpY" : "actionUpZ")->setChecked(true);

  mode_label_->setText(camera ? tr("Mouse: <b>Camera</b>") : tr("Mouse: <b style='color:#ff8a1e'>Point</b>"));
  mode_label_->setToolTip(tr("M switches between moving the camera and moving a control point"));
  axis_label_->setText(doc_->axis() == Axis::None ? tr("Axis: <b>Free</b> (view plane)")
                                                  : tr("Axis: <b>%1</b>").arg(to_string(doc_->axis())));
  axis_label_->setToolTip(tr("X / Y / Z constrain point movement; the active key again frees it"));

  action("actionEditMode")->setChecked(doc_->edit_mode());
  action("actionSnapToVolume")->setChecked(doc_->snap_to_volume());
  edit_label_->setText(doc_->edit_mode() ? tr("<b style='color:#2a9d8f'>EDIT</b> skeleton%1")
                                               .arg(doc_->snap_to_volume() ? tr(" · snap") : QString())
                                         : tr("Pose"));
  edit_label_->setToolTip(tr("Tab switches between posing and editing the skeleton / pseudo mesh"));

  const int sel = doc_->selected_joint();
  action("actionSetParent")->setEnabled(sel >= 0);
  action("actionExportSkeleton")->setEnabled(doc_->has_skeleton());
  action("actionAddHandle")->setEnabled(sel >= 0 && !doc_->is_handle(sel));
  action("actionRemoveHandle")->setEnabled(sel >= 0 && doc_->is_handle(sel));
  action("actionImportSkeleton")->setEnabled(doc_->has_mesh());
  for (const char* n : {"actionExtrudeJoint", "actionDeleteJoint", "actionRenameJoint"})
    action(QLatin1String(n))->setEnabled(sel >= 0);
}

void MainWindow::update_title() {
  const QString name = doc_->display_name();
  setWindowTitle(name.isEmpty() ? QStringLiteral("ZooWorld") : tr("%1[*] — ZooWorld").arg(name));
  setWindowModified(doc_->is_modified());
}

void MainWindow::update_mesh_info() {
  if (!doc_->has_mesh()) {
    info_label_->clear();
    return;
  }
  const QLocale loc;
  QString t = tr("%1 vertices · %2 triangles")
                  .arg(loc.toString(doc_->mesh().vertex_count()), loc.toString(doc_->mesh().face_count()));
  if (doc_->has_skeleton())
    t += tr(" · %1 joints · %2 control points")
             .arg(doc_->joint_count())
             .arg(static_cast<int>(doc_->handle_targets().size()));
  info_label_->setText(t);
  sync_from_document();
}

// ---- files -----------------------------------------------------------------------------------------------

bool MainWindow::confirm_discard() {
  if (!doc_->is_modified()) return true;
  const QString text = tr("'%1' has unsaved changes (skeleton, control points, pose).\n\nDiscard them?")
                           .arg(doc_->display_name());
  QMessageBox::StandardButton answer;
  if (unsaved_handler_) {
    answer = unsaved_handler_(text);
  } else {
    answer = QMessageBox::warning(this, tr("Unsaved changes"), text, QMessageBox::Discard | QMessageBox::Cancel,
                                  QMessageBox::Cancel);
  }
  return answer == QMessageBox::Discard;
}

bool MainWindow::open_file(const QString& path) {
  if (is_project_file(path)) return open_project(path);
  if (is_skeleton_file(path)) return import_skeleton(path);
  return open_mesh(path);
}

bool MainWindow::open_mesh(const QString& path) {
  if (!confirm_discard()) return false;
  QElapsedTimer t;
  t.start();
  QApplication::setOverrideCursor(Qt::WaitCursor);
  try {
    doc_->open_mesh_file(path);
  } catch (const zoo::Error& e) {
    QApplication::restoreOverrideCursor();
    show_error(tr("Cannot open mesh"), QString::fromStdString(e.what()));
    return false;
  } catch (const std::exception& e) {
    QApplication::restoreOverrideCursor();
    show_error(tr("Cannot open mesh"), tr("%1: %2").arg(path, QString::fromStdString(e.what())));
    return false;
  }
  QApplication::restoreOverrideCursor();
  last_dir_ = QFileInfo(path).absolutePath();
  add_recent(QFileInfo(path).absoluteFilePath());
  statusBar()->showMessage(tr("Opened %1 (%2 vertices) in %3 s — import a skeleton with Ctrl+I")
                               .arg(QFileInfo(path).fileName(), QLocale().toString(doc_->mesh().vertex_count()))
                               .arg(static_cast<double>(t.elapsed()) / 1000.0, 0, 'f', 2),
                           8000);
  return true;
}

bool MainWindow::import_skeleton(const QString& path) {
  if (!doc_->has_mesh()) {
    show_error(tr("Cannot import skeleton"), tr("Open a mesh first: a skeleton is placed inside a mesh."));
    return false;
  }
  try {
    doc_->import_skeleton_file(path);
  } catch (const zoo::Error& e) {
    show_error(tr("Cannot import skeleton"), QString::fromStdString(e.what()));
    return false;
  } catch (const std::exception& e) {
    show_error(tr("Cannot import skeleton"), tr("%1: %2").arg(path, QString::fromStdString(e.what())));
    return false;
  }
  last_dir_ = QFileInfo(path).absolutePath();
  statusBar()->showMessage(tr("Imported %1 joints from %2 — click a joint, C makes it a control point, M to move it")
                               .arg(doc_->joint_count())
                               .arg(QFileInfo(path).fileName()),
                           8000);
  return true;
}

void MainWindow::new_from_mesh_dialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("New from Mesh"), last_dir_, mesh_filter());
  if (!path.isEmpty()) open_mesh(path);
}

void MainWindow::open_dialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open"), last_dir_, open_filter());
  if (!path.isEmpty()) open_file(path);
}

void MainWindow::import_skeleton_dialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Import Skeleton"), last_dir_, skeleton_filter());
  if (!path.isEmpty()) import_skeleton(path);
}

QStringList MainWindow::recent_files() const { return settings().value(QStringLiteral("recentFiles")).toStringList(); }

void MainWindow::add_recent(const QString& path) {
  QSettings s = settings();
  QStringList list = s.value(QStringLiteral("recentFiles")).toStringList();
  list.removeAll(path);
  list.prepend(path);
  while (list.size() > kMaxRecent) list.removeLast();
  s.setValue(QStringLiteral("recentFiles"), list);
  rebuild_recent_menu();
}

void MainWindow::rebuild_recent_menu() {
  recent_menu_->clear();
  const QStringList list = recent_files();
  for (int i = 0; i < list.size(); ++i) {
    const QString& path = list[i];
    QAction* a = recent_menu_->addAction(QStringLiteral("&%1 %2").arg((i + 1) % 10).arg(QFileInfo(path).fileName()));
    a->setToolTip(path);
    a->setStatusTip(path);
    connect(a, &QAction::triggered, this, [this, path] {
      if (!open_file(path) && !QFileInfo::exists(path)) {
        QSettings s = settings();
        QStringList l = s.value(QStringLiteral("recentFiles")).toStringList();
        l.removeAll(path);
        s.setValue(QStringLiteral("recentFiles"), l);
        rebuild_recent_menu();
      }
    });
  }
  if (!list.isEmpty()) {
    recent_menu_->addSeparator();
    recent_menu_->addAction(tr("Clear List"), this, [this] {
      settings().remove(QStringLiteral("recentFiles"));
      rebuild_recent_menu();
    });
  }
  recent_menu_->setEnabled(!list.isEmpty());
}

void MainWindow::read_settings() {
  QSettings s = settings();
  if (!restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray())) resize(1280, 800);
  restoreState(s.value(QStringLiteral("window/state")).toByteArray());
  last_dir_ = s.value(QStringLiteral("lastDirectory")).toString();
  DisplaySettings d = doc_->display();
  d.wireframe = s.value(QStringLiteral("display/wireframe"), d.wireframe).toBool();
  d.show_grid = s.value(QStringLiteral("display/grid"), d.show_grid).toBool();
  d.skeleton_in_front = s.value(QStringLiteral("display/skeletonInFront"), d.skeleton_in_front).toBool();
  doc_->set_display(d);
  rebuild_recent_menu();
}

void MainWindow::write_settings() const {
  QSettings s = settings();
  s.setValue(QStringLiteral("window/geometry"), saveGeometry());
  s.setValue(QStringLiteral("window/state"), saveState());
  s.setValue(QStringLiteral("lastDirectory"), last_dir_);
  const DisplaySettings& d = doc_->display();
  s.setValue(QStringLiteral("display/wireframe"), d.wireframe);
  s.setValue(QStringLiteral("display/grid"), d.show_grid);
  s.setValue(QStringLiteral("display/skeletonInFront"), d.skeleton_in_front);
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!confirm_discard()) {
    e->ignore();
    return;
  }
  write_settings();
  discard_recovery();  // a clean exit: nothing to recover next time
  e->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  if (e->mimeData()->hasUrls())
    for (const QUrl& u : e->mimeData()->urls())
      if (u.isLocalFile() && (is_mesh_file(u.toLocalFile()) || is_skeleton_file(u.toLocalFile()) ||
                              is_project_file(u.toLocalFile()))) {
        e->acceptProposedAction();
        return;
      }
  e->ignore();
}

void MainWindow::dropEvent(QDropEvent* e) {
  QStringList meshes, skeletons;
  for (const QUrl& u : e->mimeData()->urls()) {
    if (!u.isLocalFile()) continue;
    const QString p = u.toLocalFile();
    if (is_project_file(p)) {
      e->acceptProposedAction();
      open_project(p);
      return;
    }
    if (is_skeleton_file(p))
      skeletons << p;
    else if (is_mesh_file(p))
      meshes << p;
  }
  e->acceptProposedAction();
  if (!meshes.isEmpty() && !open_mesh(meshes.front())) return;
  if (!skeletons.isEmpty()) import_skeleton(skeletons.front());
}

// ---- projects --------------------------------------------------------------------------------------------

bool MainWindow::open_project(const QString& path) {
  if (!confirm_discard()) return false;
  QElapsedTimer t;
  t.start();
  std::vector<std::string> warnings;
  QApplication::setOverrideCursor(Qt::WaitCursor);
  try {
    doc_->open_project_file(path, &warnings);
  } catch (const std::exception& e) {
    QApplication::restoreOverrideCursor();
    show_error(tr("Cannot open project"), QString::fromStdString(e.what()));
    return false;
  }
  QApplication::restoreOverrideCursor();
  last_dir_ = QFileInfo(path).absolutePath();
  add_recent(QFileInfo(path).absoluteFilePath());
  build_project_rig();
  QString text = tr("Opened %1 in %2 s").arg(QFileInfo(path).fileName()).arg(static_cast<double>(t.elapsed()) / 1000.0, 0, 'f', 2);
  if (!warnings.empty()) text += QStringLiteral(" — ") + QString::fromStdString(warnings.front());
  statusBar()->showMessage(text, 10000);
  return true;
}

void MainWindow::build_project_rig() {
  if (!doc_->base_project() || !doc_->has_skeleton() || doc_->skeleton().bone_count() == 0) return;
  if (!dynamic_cast<const RigPoseEngine*>(&doc_->pose_engine())) return;
  Project p = *doc_->base_project();
  // The rig with the project's pseudo-mesh settings and cached weights (bone heat only if they are stale).
  rig_builder_->start_job([p = std::move(p)](const ProgressCallback& cb) { return rig_from_project(p, cb); });
  rig_progress_->setValue(0);
  rig_progress_->show();
  rig_cancel_->show();
}

const Rig* MainWindow::current_rig() const {
  const auto* e = dynamic_cast<const RigPoseEngine*>(&doc_->pose_engine());
  return e && e->has_rig() && doc_->rig_matches_document(*e->rig()) ? e->rig() : nullptr;
}

// ---- export ----------------------------------------------------------------------------------------------

namespace {
const QString kExportFormatKey = QStringLiteral("export/format");
const QString kExportDirKey = QStringLiteral("export/lastDir");

/// A clip "is an animation" when some track has a key; the document always has a clip (an empty one until the
/// first key), and exporting its rest pose 24 times is not what anybody wants.
bool has_keys(const AnimationClip& clip) {
  for (const AnimationTrack& t : clip.tracks)
    if (!t.keys.empty()) return true;
  return false;
}
}  // namespace

void MainWindow::set_export_dialog_handler(std::function<bool(ExportDialog&)> handler) {
  export_dialog_handler_ = std::move(handler);
}

bool MainWindow::export_animation_dialog() {
  if (export_runner_->running()) {
    show_error(tr("Export"), tr("An export is already running; wait for it or cancel it first."));
    return false;
  }
  // The clip for the dialog's defaults; start_export takes its own snapshot (the same project).
  std::optional<AnimationClip> clip;
  try {
    const Project p = doc_->to_project(current_rig());
    clip = p.animation;
  } catch (const std::exception& e) {
    show_error(tr("Cannot export"), QString::fromStdString(e.what()));
    return false;
  }
  if (!clip || !has_keys(*clip)) {
    show_error(tr("Nothing to export"),
               tr("The document has no animation to export: no key on the timeline.\nKey a pose first (I keys the "
                  "selected control point at the current frame), or open a project that has an animation."));
    return false;
  }
  // Suggested file: the last export folder (else the project's or the mesh's), the document's name, the last
  // format's extension.
  QSettings s = settings();
  const QString source = !doc_->project_path().isEmpty() ? doc_->project_path() : doc_->mesh_path();
  const QString dir = s.value(kExportDirKey, QFileInfo(source).absolutePath()).toString();
  const QString ext = s.value(kExportFormatKey, QStringLiteral("glb")).toString();
  const QString name = QFileInfo(source).completeBaseName().isEmpty() ? QStringLiteral("animation")
                                                                      : QFileInfo(source).completeBaseName();
  ExportDialog dialog(*clip, dir + QLatin1Char('/') + name + QLatin1Char('.') + ext, this);
  const bool go = export_dialog_handler_ ? export_dialog_handler_(dialog) : dialog.exec() == QDialog::Accepted;
  if (!go) return false;
  const ExportOptions o = dialog.options();
  s.setValue(kExportFormatKey, QString::fromLatin1(export_format_extension(o.format)));
  s.setValue(kExportDirKey, QFileInfo(QString::fromStdString(o.path)).absolutePath());
  return start_export(o);
}

bool MainWindow::start_export(const ExportOptions& options) {
  if (export_runner_->running()) {
    show_error(tr("Export"), tr("An export is already running; wait for it or cancel it first."));
    return false;
  }
  Project p;
  try {
    // The project as it would be saved now: skeleton, handles, the animation, and the rig in use's weights
    // (so the worker rebuilds the rig from them without bone heat).
    p = doc_->to_project(current_rig());
    const std::optional<AnimationClip>& clip = p.animation;
    if (!clip || !has_keys(*clip)) {
      show_error(tr("Nothing to export"),
                 tr("The document has no animation to export: no key on the timeline.\nKey a pose first (I keys "
                    "the selected control point at the current frame), or open a project that has an animation."));
      return false;
    }
  } catch (const std::exception& e) {
    show_error(tr("Cannot export"), QString::fromStdString(e.what()));
    return false;
  }
  if (!export_runner_->start(p, doc_->project_path(), options)) return false;
  action(QStringLiteral("actionExport"))->setEnabled(false);
  // Not modal: the window stays usable while the export runs (it works on a snapshot of the document).
  export_progress_ = new QProgressDialog(tr("Exporting %1…").arg(QFileInfo(QString::fromStdString(options.path)).fileName()),
                                         tr("Cancel"), 0, 100, this);
  export_progress_->setObjectName(QStringLiteral("exportProgress"));
  export_progress_->setWindowTitle(tr("Export"));
  export_progress_->setWindowModality(Qt::NonModal);
  export_progress_->setAutoClose(false);
  export_progress_->setAutoReset(false);
  export_progress_->setMinimumDuration(300);  // quick exports never show it
  export_progress_->setValue(0);
  connect(export_progress_, &QProgressDialog::canceled, export_runner_, &ExportRunner::cancel);
  statusBar()->showMessage(tr("Exporting to %1…").arg(QDir::toNativeSeparators(QString::fromStdString(options.path))));
  return true;
}

void MainWindow::on_export_ended() {
  action(QStringLiteral("actionExport"))->setEnabled(true);
  if (export_progress_) {
    export_progress_->disconnect(this);
    disconnect(export_progress_, nullptr, export_runner_, nullptr);
    export_progress_->hide();
    export_progress_->setObjectName(QString());  // findChild("exportProgress") finds only a live one
    export_progress_->deleteLater();
    export_progress_ = nullptr;
  }
}

bool MainWindow::save() {
  if (doc_->project_path().isEmpty()) return save_as();
  return save_to(doc_->project_path());
}

bool MainWindow::save_as() {
  QString suggestion = doc_->project_path();
  if (suggestion.isEmpty() && !doc_->mesh_path().isEmpty())
    suggestion = QFileInfo(doc_->mesh_path()).absolutePath() + QLatin1Char('/') +
                 QFileInfo(doc_->mesh_path()).completeBaseName() + QStringLiteral(".zoo");
  QString path = save_path_handler_ ? save_path_handler_(suggestion)
                                    : QFileDialog::getSaveFileName(this, tr("Save Project"), suggestion,
                                                                   tr("ZooWorld projects (*.zoo)"));
  if (path.isEmpty()) return false;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".zoo");
  return save_to(path);
}

bool MainWindow::save_to(const QString& path) {
  try {
    doc_->save_project_file(path, current_rig());
  } catch (const std::exception& e) {
    show_error(tr("Cannot save project"), QString::fromStdString(e.what()));
    return false;
  }
  add_recent(QFileInfo(path).absoluteFilePath());
  discard_recovery();
  update_title();
  statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(path).fileName()), 5000);
  return true;
}

void MainWindow::set_save_path_handler(std::function<QString(const QString&)> handler) {
  save_path_handler_ = std::move(handler);
}

QString MainWindow::recovery_file() const { return recovery_path_.isEmpty() ? recovery_path() : recovery_path_; }

void MainWindow::set_recovery_file(const QString& path) { recovery_path_ = path; }

bool MainWindow::autosave() {
  if (!doc_->is_modified() || !doc_->has_skeleton() || doc_->mesh_path().isEmpty()) return false;
  try {
    doc_->write_project_copy(recovery_file(), current_rig());
  } catch (const std::exception& e) {
    statusBar()->showMessage(tr("Autosave failed: %1").arg(QString::fromStdString(e.what())), 8000);
    return false;
  }
  QSettings s = settings();
  s.setValue(QStringLiteral("recovery/project"), doc_->project_path());
  return true;
}

void MainWindow::discard_recovery() {
  const QString f = recovery_file();
  QFile::remove(f);
  QFile::remove(QString::fromStdString(weights_sidecar_path(f.toStdString())));
}

bool MainWindow::has_recovery() const { return QFileInfo::exists(recovery_file()); }

bool MainWindow::offer_recovery() {
  if (!has_recovery()) return false;
  const QString original = settings().value(QStringLiteral("recovery/project")).toString();
  const QString text = tr("ZooWorld did not close cleanly last time. Recover the autosaved work%1?")
                           .arg(original.isEmpty() ? QString() : tr(" on %1").arg(QFileInfo(original).fileName()));
  const bool yes = recovery_handler_ ? recovery_handler_(text)
                                     : QMessageBox::question(this, tr("Recover work"), text,
                                                             QMessageBox::Yes | QMessageBox::No) == QMessageBox::Yes;
  if (!yes) {
    discard_recovery();
    return false;
  }
  try {
    doc_->open_project_file(recovery_file());
  } catch (const std::exception& e) {
    show_error(tr("Cannot recover"), QString::fromStdString(e.what()));
    discard_recovery();
    return false;
  }
  doc_->set_project_path(original);  // Save writes where the work came from (or asks for a name)
  doc_->mark_modified();
  build_project_rig();
  update_title();
  statusBar()->showMessage(tr("Recovered the autosaved work — save it to keep it"), 8000);
  return true;
}

void MainWindow::set_recovery_handler(std::function<bool(const QString& text)> handler) {
  recovery_handler_ = std::move(handler);
}

// ---- rig -------------------------------------------------------------------------------------------------

bool MainWindow::has_rig() const {
  const auto* e = dynamic_cast<const RigPoseEngine*>(&doc_->pose_engine());
  return e && e->has_rig() && doc_->has_skeleton() && rig_fits(*e->rig(), doc_->mesh(), doc_->skeleton());
}

void MainWindow::build_rig(bool force) {
  if (!doc_->has_mesh() || !doc_->has_skeleton() || doc_->skeleton().bone_count() == 0) {
    if (rig_builder_->running()) rig_builder_->cancel();
    return;
  }
  if (!dynamic_cast<const RigPoseEngine*>(&doc_->pose_engine())) return;  // a custom engine: nothing to build
  if (!force && has_rig()) return;
  // With the document's settings: δ, per-bone δ, pseudo-vertex offsets, influences, skinning, ARAP (and the
  // project's cached weights while they still fit); Rebuild Rig (force) computes the weights again.
  Project p = doc_->rig_project();
  if (force) p.weights.reset();
  // zoo::rig_from_project with the document's mesh in memory (no file read; a pseudo-mesh edit keeps the
  // rig and its weights instead: Rig::set_pseudo_mesh).
  rig_builder_->start_job([p = std::move(p), mesh = doc_->mesh()](const ProgressCallback& cb) {
    return rig_from_project(p, mesh, cb);
  });
  rig_progress_->setValue(0);
  rig_progress_->show();
  rig_cancel_->show();
  statusBar()->showMessage(tr("Building the rig (pseudo mesh, skin weights)… the window stays usable"), 5000);
}

void MainWindow::on_rig_progress(double fraction, const QString& stage) {
  rig_progress_->setValue(static_cast<int>(fraction * 100.0 + 0.5));
  rig_progress_->setFormat(stage.isEmpty() ? tr("rig %p%") : tr("%1 %p%").arg(stage));
}

void MainWindow::on_rig_finished(double seconds) {
  rig_progress_->hide();
  rig_cancel_->hide();
  statusBar()->showMessage(tr("Rig ready in %1 s (%2 skin weights per vertex) — drag a control point to pose")
                               .arg(seconds, 0, 'f', 2)
                               .arg(has_rig() ? dynamic_cast<const RigPoseEngine&>(doc_->pose_engine())
                                                    .rig()->options().weights.influences
                                              : 0),
                           8000);
}

void MainWindow::on_rig_stopped(const QString& text) {
  rig_progress_->hide();
  rig_cancel_->hide();
  if (!text.isEmpty()) statusBar()->showMessage(text, 10000);
}

// ---- skeleton edit mode / pseudo-mesh editing (issue 4, deliverables 5 and 6) ------------------------------

void MainWindow::refresh_pseudo_mesh() {
  if (!doc_->has_mesh() || !doc_->has_skeleton() || doc_->skeleton().bone_count() == 0) return;
  const auto* engine = dynamic_cast<const RigPoseEngine*>(&doc_->pose_engine());
  if (!engine) return;
  if (!has_rig()) {  // no rig yet (or one being built for other settings): build it with these
    build_rig();
    return;
  }
  try {
    // The skin weights do not depend on the pseudo mesh: the rig keeps its surface, weights and skinner and
    // takes the new pseudo mesh (its ARAP factor follows at the next pose: milliseconds), so the P
    // wireframe follows a drag live. The rig lives on the GUI thread only (exports and rebuilds copy).
    const Project p = doc_->rig_project();
    std::shared_ptr<Rig> rig = engine->shared_rig();
    rig->set_pseudo_mesh(pseudo_mesh_from_project(p), rig_options_from_project(p).pseudo);
    doc_->set_pose_engine(std::make_unique<RigPoseEngine>(std::move(rig)));
  } catch (const std::exception& e) {
    statusBar()->showMessage(tr("Pseudo mesh not rebuilt: %1").arg(QString::fromStdString(e.what())), 8000);
  }
}

bool MainWindow::export_skeleton(const QString& path) {
  try {
    doc_->export_skeleton_file(path);
  } catch (const std::exception& e) {
    show_error(tr("Cannot export skeleton"), QString::fromStdString(e.what()));
    return false;
  }
  statusBar()->showMessage(tr("Exported %1 joints to %2").arg(doc_->joint_count()).arg(QFileInfo(path).fileName()), 5000);
  return true;
}

void MainWindow::set_export_skeleton_path_handler(std::function<QString(const QString&)> handler) {
  export_skeleton_path_handler_ = std::move(handler);
}

void MainWindow::export_skeleton_dialog() {
  if (!doc_->has_skeleton()) return;
  QString suggestion = doc_->skeleton_path();
  if (suggestion.isEmpty() || !suggestion.endsWith(QStringLiteral(".txt")))
    suggestion = (last_dir_.isEmpty() ? QDir::homePath() : last_dir_) + QStringLiteral("/skeleton.txt");
  QString path = export_skeleton_path_handler_
                     ? export_skeleton_path_handler_(suggestion)
                     : QFileDialog::getSaveFileName(this, tr("Export Skeleton"), suggestion,
                                                    tr("Skeleton, the original's text format (*.txt)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".txt");
  export_skeleton(path);
}

void MainWindow::set_parent_dialog() {
  const int j = doc_->selected_joint();
  if (j < 0 || !doc_->has_skeleton()) return;
  const Skeleton& k = doc_->skeleton();
  QStringList names;
  for (int i = 0; i < k.joint_count(); ++i)
    if (i != j) names << QString::fromStdString(k.joint(i).name);
  const int parent = k.joint(j).parent;
  const int current = parent >= 0 ? static_cast<int>(names.indexOf(QString::fromStdString(k.joint(parent).name))) : 0;
  bool ok = false;
  const QString name = QInputDialog::getItem(this, tr("Set Parent"),
                                             tr("New parent of '%1':").arg(QString::fromStdString(k.joint(j).name)),
                                             names, std::max(current, 0), false, &ok);
  if (ok && !name.isEmpty()) doc_->set_joint_parent(j, k.find(name.toStdString()));
}

// ---- help ------------------------------------------------------------------------------------------------

void MainWindow::show_shortcuts() {
  auto* dlg = new QDialog(this);
  dlg->setObjectName(QStringLiteral("ShortcutsDialog"));
  dlg->setAttribute(Qt::WA_DeleteOnClose);
  dlg->setWindowTitle(tr("Keyboard Shortcuts — ZooWorld"));
  auto* table = new QTableWidget(dlg);
  table->setObjectName(QStringLiteral("ShortcutsTable"));
  const auto& keys = key_bindings();
  table->setColumnCount(3);
  table->setRowCount(static_cast<int>(keys.size()));
  table->setHorizontalHeaderLabels({tr("Input"), tr("Action"), tr("From")});
  for (int r = 0; r < static_cast<int>(keys.size()); ++r) {
    auto* in = new QTableWidgetItem(keys[r].input);
    QFont f = in->font();
    f.setBold(true);
    in->setFont(f);
    table->setItem(r, 0, in);
    table->setItem(r, 1, new QTableWidgetItem(keys[r].action));
    table->setItem(r, 2, new QTableWidgetItem(keys[r].original ? tr("original (Table 1)") : tr("ZooWorld")));
  }
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->verticalHeader()->hide();
  table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  table->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
  table->horizontalHeader()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
  table->setWordWrap(true);
  table->resizeRowsToContents();
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dlg);
  connect(buttons, &QDialogButtonBox::rejected, dlg, &QDialog::close);
  auto* layout = new QVBoxLayout(dlg);
  layout->addWidget(new QLabel(tr("The first eight rows are the original prototype's controls (report, Table 1)."), dlg));
  layout->addWidget(table);
  layout->addWidget(buttons);
  dlg->resize(760, 620);
  dlg->show();
}

void MainWindow::show_about() {
  QMessageBox::about(
      this, tr("About ZooWorld"),
      tr("<h3>ZooWorld %1</h3>"
         "<p>Pose and animate animal meshes with skeleton-based As-Rigid-As-Possible deformation.</p>"
         "<p>Pose engine: %2<br>%3<br>Qt %4</p>")
          .arg(QStringLiteral(ZOO_VERSION_STRING),
               QString::fromLatin1(doc_->pose_engine().name()), viewport_->gl_info(), QString::fromLatin1(qVersion())));
}

}  // namespace zoo::ui
