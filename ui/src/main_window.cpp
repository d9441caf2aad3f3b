#include "zoo/ui/main_window.h"

#include <QActionGroup>
#include <QSpinBox>
#include <QFormLayout>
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
#include "zoo/mesh_io.h"
#include "zoo/ui/app_icon.h"
#include "zoo/ui/gait_dialog.h"
#include "zoo/ui/skeleton_controller.h"
#include "zoo/ui/document.h"
#include "zoo/ui/export_controller.h"
#include "zoo/ui/export_dialog.h"
#include "zoo/ui/file_controller.h"
#include "zoo/ui/help_dialogs.h"
#include "zoo/ui/prompts.h"
#include "zoo/ui/joint_tree.h"
#include "zoo/ui/timeline.h"
#include "zoo/ui/action_manager.h"
#include "zoo/ui/key_bindings.h"
#include "zoo/ui/pseudo_mesh_panel.h"
#include "zoo/ui/rig_builder.h"
#include "zoo/ui/rig_controller.h"
#include "zoo/ui/viewport.h"
#include "zoo/ui/weights_controller.h"

namespace zoo::ui {
namespace {

QSettings settings() { return QSettings(QStringLiteral("ZooWorld"), QStringLiteral("ZooWorld")); }

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      doc_(new Document(this)),
      viewport_(new Viewport(doc_, this)),
      joints_(new JointTreePanel(doc_, this)),
      prompts_(std::make_unique<DialogPrompts>(this)) {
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

  auto ask = [this]() -> Prompts& { return *prompts_; };
  auto rig_in_use = [this] { return doc_->rig_in_use(); };
  files_ = new FileController(doc_, ask, rig_in_use, this);
  auto status = [this](const QString& text, int ms) { statusBar()->showMessage(text, ms); };
  connect(files_, &FileController::statusText, this, status);
  connect(files_, &FileController::projectOpened, this, [this] { doc_->build_project_rig(); });
  connect(files_, &FileController::recentFilesChanged, this, [this] { rebuild_recent_menu(); });

  create_actions();
  exports_ = new ExportController(doc_, this, action("actionExport"), ask, rig_in_use);
  connect(exports_, &ExportController::statusText, this, status);
  skeletons_ = new SkeletonController(doc_, viewport_, this, action("actionAutoSkeleton"));
  connect(skeletons_, &SkeletonController::statusText, this, status);
  create_menus();
  create_toolbar();
  create_status_bar();
  weights_ = new WeightsController(doc_, viewport_, this);  // the Weights menu, the Weight Paint panel
  connect(weights_, &WeightsController::statusText, this, status);
  for (QAction* m : menuBar()->actions())  // its dock's toggle at the end of the View menu
    if (m->menu() && m->text() == QStringLiteral("&View")) {
      QAction* dock = weights_->dock()->toggleViewAction();
      dock->setText(tr("W&eight Paint Panel"));
      m->menu()->addAction(dock);
    }

  connect(doc_, &Document::modifiedChanged, this, [this] { update_title(); });
  connect(doc_, &Document::changed, this, [this](const DocumentChange& c) {
    if (c.has(DocumentChange::Reset)) update_title();
    if (c.any(DocumentChange::Reset | DocumentChange::Skeleton | DocumentChange::Handles | DocumentChange::Clip))
      update_mesh_info();
    // While a joint is dragged in edit mode the rig waits for the end of the drag (skeletonDragFinished).
    if (c.has(DocumentChange::Skeleton) && !doc_->skeleton_drag_active()) doc_->build_rig();
    // The pseudo mesh follows its edits at once (a reset's pseudo edits come with its new rig).
    if (c.has(DocumentChange::PseudoEdits) && !c.has(DocumentChange::Reset)) doc_->refresh_pseudo_mesh();
    if (c.any(DocumentChange::UpAxis | DocumentChange::RefineSurface | DocumentChange::Handles)) sync_from_document();
  });
  connect(doc_, &Document::skeletonDragFinished, this, [this] {
    update_mesh_info();
    doc_->build_rig();
  });
  connect(doc_, &Document::editModeChanged, this, [this] { sync_from_document(); });
  connect(doc_, &Document::snapToVolumeChanged, this, [this] { sync_from_document(); });
  const RigController* builds = &doc_->rig_controller();
  connect(builds, &RigController::buildStarted, this, &MainWindow::on_rig_build_started);
  connect(builds, &RigController::buildProgress, this, &MainWindow::on_rig_progress);
  connect(builds, &RigController::buildFinished, this, &MainWindow::on_rig_finished);
  connect(builds, &RigController::buildDiscarded, this, [this] { on_rig_stopped(QString()); });
  connect(builds, &RigController::buildFailed, this, [this](const QString& text) {
    on_rig_stopped(tr("Rig not built: %1 — dragging moves only the control points").arg(text));
  });
  connect(builds, &RigController::buildCancelled, this, [this] {
    on_rig_stopped(tr("Rig building cancelled — dragging moves only the control points (Edit ▸ Rebuild Rig)"));
  });
  connect(doc_, &Document::displayChanged, this, [this] { sync_from_document(); });
  connect(doc_, &Document::mouseModeChanged, this, [this] { sync_from_document(); });
  connect(doc_, &Document::autoKeyChanged, this, [this] { sync_from_document(); });
  connect(doc_, &Document::axisChanged, this, [this] { sync_from_document(); });
  connect(doc_, &Document::selectionChanged, this, [this] { sync_from_document(); });
  connect(doc_, &Document::message, this, [this](const QString& text) { statusBar()->showMessage(text, 5000); });
  connect(viewport_, &Viewport::dragStats, this, [this](double solve_ms, double fps) {
    const FrameStats& s = viewport_->frame_stats();
    QString text = tr("solve %1 ms · upload %2 ms · %3 fps")
                       .arg(solve_ms, 0, 'f', 2)
                       .arg(s.upload_ms, 0, 'f', 2)
                       .arg(fps, 0, 'f', 0);
    if (const RigController& rig = doc_->rig_controller(); rig.has_rig()) {
      const zoo::PoseStats& r = rig.last_rig_stats();
      text += tr(" (ARAP %1 · fit %2 · skin %3 ms)")
                  .arg(r.arap_ms, 0, 'f', 2)
                  .arg(r.fit_ms, 0, 'f', 2)
                  .arg(r.skin_ms, 0, 'f', 2);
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

void MainWindow::set_prompts(std::unique_ptr<Prompts> prompts) {
  prompts_ = prompts ? std::move(prompts) : std::make_unique<DialogPrompts>(this);
}

// ---- actions ---------------------------------------------------------------------------------------------

namespace {
// Edit ▸ Up Axis, in UpAxis order.
const char* const kUpActions[6] = {"actionUpY",    "actionUpZ", "actionUpNegY",
                                   "actionUpNegZ", "actionUpX", "actionUpNegX"};
// Skeleton ▸ Forward Axis, in Document::forward_axis() order.
const char* const kForwardActions[6] = {"actionForwardPX", "actionForwardNX", "actionForwardPY",
                                        "actionForwardNY", "actionForwardPZ", "actionForwardNZ"};
}  // namespace

void MainWindow::create_actions() {
  // Every action comes from the key table (key_bindings.h); the Viewport-scope ones run on the viewport,
  // the Window-scope ones are connected here, the Timeline-scope ones by the timeline panel.
  make_actions(ActionScope::Viewport, this, viewport_);
  for (const ActionSpec& spec : action_table()) {
    if (spec.scope != ActionScope::Window) continue;
    if (spec.id == std::string_view("actionUndo") || spec.id == std::string_view("actionRedo")) {
      const bool undo = spec.id == std::string_view("actionUndo");
      QAction* a = undo ? doc_->undo_stack()->createUndoAction(this, action_text(spec))
                        : doc_->undo_stack()->createRedoAction(this, action_text(spec));
      apply_action_spec(a, spec, /*set_text=*/false);  // the stack's text names the step ("Undo Move")
      a->setIcon(style()->standardIcon(undo ? QStyle::SP_ArrowBack : QStyle::SP_ArrowForward));
      addAction(a);
      continue;
    }
    make_action(spec, this);
  }
  for (QAction* a : timeline_->actions()) addAction(a);  // its keys work wherever the focus is

  auto on = [this](const char* id, auto slot) { connect(action(QLatin1String(id)), &QAction::triggered, this, slot); };
  on("actionNewFromMesh", [this] { files_->new_from_mesh_dialog(this); });
  on("actionOpen", [this] { files_->open_dialog(this); });
  on("actionSave", [this] { files_->save(); });
  on("actionSaveAs", [this] { files_->save_as(); });
  on("actionImportSkeleton", [this] { files_->import_skeleton_dialog(this); });
  on("actionExportSkeleton", [this] { files_->export_skeleton_dialog(); });
  on("actionExport", [this] { exports_->export_animation_dialog(); });
  on("actionQuit", [this] { close(); });
  on("actionRenameJoint", [this] {
    const int j = doc_->selected_joint();
    if (j < 0 || !doc_->has_skeleton()) return;
    bool ok = false;
    const QString name = QInputDialog::getText(this, tr("Rename Joint"), tr("New name:"), QLineEdit::Normal,
                                               QString::fromStdString(doc_->skeleton().joint(j).name), &ok);
    if (ok) doc_->rename_joint(j, name);
  });
  on("actionSetParent", [this] { set_parent_dialog(); });
  on("actionGenerateGait", [this] { generate_gait_dialog(); });
  on("actionRebuildRig", [this] { doc_->build_rig(true); });
  on("actionShortcuts", [this] { show_shortcuts_dialog(this); });
  on("actionOnionSettings", [this] { onion_settings_dialog(); });
  on("actionAbout", [this] { show_about_dialog(this, doc_->rig_controller().name(), viewport_->gl_info()); });
  action("actionQuit")->setMenuRole(QAction::QuitRole);
  action("actionAbout")->setMenuRole(QAction::AboutRole);
  action("actionNewFromMesh")->setIcon(style()->standardIcon(QStyle::SP_FileIcon));
  action("actionOpen")->setIcon(style()->standardIcon(QStyle::SP_DialogOpenButton));
  action("actionSave")->setIcon(style()->standardIcon(QStyle::SP_DialogSaveButton));
  action("actionEditMode")->setIconText(tr("Edit"));
  action("actionSnapToVolume")->setIconText(tr("Snap"));

  // Exclusive choices: one checked action per group.
  up_group_ = new QActionGroup(this);
  for (const char* n : kUpActions) up_group_->addAction(action(QLatin1String(n)));
  mode_group_ = new QActionGroup(this);
  for (const char* n : {"actionModeCamera", "actionModePoint", "actionModeRotate"})
    mode_group_->addAction(action(QLatin1String(n)));
  forward_group_ = new QActionGroup(this);
  for (const char* n : kForwardActions) forward_group_->addAction(action(QLatin1String(n)));
  axis_group_ = new QActionGroup(this);
  for (const char* n : {"actionAxisFree", "actionAxisX", "actionAxisY", "actionAxisZ"})
    axis_group_->addAction(action(QLatin1String(n)));
}

void MainWindow::create_menus() {
  const auto menus = build_menus(menuBar(), [this](const char* id) { return action(QLatin1String(id)); });
  // Open Recent sits after Open (its entries are the settings' list, not actions of the table).
  QMenu* file = menus.at(QStringLiteral("&File"));
  const QList<QAction*> entries = file->actions();
  const qsizetype save = entries.indexOf(action("actionSave"));
  recent_menu_ = new QMenu(tr("Open &Recent"), file);
  recent_menu_->setObjectName(QStringLiteral("menuRecent"));
  file->insertMenu(save > 0 ? entries.at(save - 1) : nullptr, recent_menu_);
  menus.at(QStringLiteral("&Edit/&Animation"))->setObjectName(QStringLiteral("menuAnimation"));

  QMenu* view = menus.at(QStringLiteral("&View"));
  view->addSeparator();
  QAction* dock = joints_->toggleViewAction();
  dock->setText(tr("Skeleton &Panel"));
  view->addAction(dock);
  dock = timeline_dock_->toggleViewAction();
  dock->setText(tr("&Timeline"));
  view->addAction(dock);
  dock = pseudo_panel_->toggleViewAction();
  dock->setText(tr("Pseudo Mesh P&anel"));
  view->addAction(dock);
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
  tb->addAction(action("actionModeRotate"));
  tb->addSeparator();
  tb->addWidget(new QLabel(tr(" Axis: "), tb));
  for (const char* n : {"actionAxisFree", "actionAxisX", "actionAxisY", "actionAxisZ"})
    tb->addAction(action(QLatin1String(n)));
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
  rig_progress_->setMaximumWidth(150);
  rig_progress_->setFormat(tr("rig %p%"));
  rig_progress_->setToolTip(tr("Building the rig (pseudo mesh and bone-heat skin weights) in the background"));
  rig_progress_->hide();
  rig_cancel_ = new QToolButton(this);
  rig_cancel_->setObjectName(QStringLiteral("rigCancel"));
  rig_cancel_->setText(tr("Cancel"));
  rig_cancel_->setToolTip(tr("Stop building the rig"));
  rig_cancel_->hide();
  connect(rig_cancel_, &QToolButton::clicked, &doc_->rig_controller(), &RigController::cancel_build);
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

void MainWindow::onion_settings_dialog() {
  QDialog dialog(this);
  dialog.setObjectName(QStringLiteral("onionSettingsDialog"));
  dialog.setWindowTitle(tr("Onion Skin Settings"));
  auto* form = new QFormLayout(&dialog);
  const DisplaySettings d = doc_->display();
  auto spin = [&](int value, int lo, int hi, const QString& label) {
    auto* box = new QSpinBox(&dialog);
    box->setRange(lo, hi);
    box->setValue(value);
    form->addRow(label, box);
    return box;
  };
  QSpinBox* before = spin(d.onion_before, 0, 10, tr("Ghosts before"));
  QSpinBox* after = spin(d.onion_after, 0, 10, tr("Ghosts after"));
  QSpinBox* step = spin(d.onion_step, 1, 100, tr("Frames between ghosts"));
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  form->addRow(buttons);
  if (dialog.exec() != QDialog::Accepted) return;
  DisplaySettings n = doc_->display();
  n.onion_before = before->value();
  n.onion_after = after->value();
  n.onion_step = step->value();
  n.onion_skin = true;
  doc_->set_display(n);
}

void MainWindow::sync_from_document() {
  const DisplaySettings& d = doc_->display();
  action("actionShowSurface")->setChecked(d.show_surface);
  action("actionTransparent")->setChecked(d.transparent);
  action("actionWireframe")->setChecked(d.wireframe);
  action("actionShowSkeleton")->setChecked(d.show_skeleton);
  action("actionShowGrid")->setChecked(d.show_grid);
  action("actionHeatMap")->setChecked(d.heat_map);
  action("actionShowPseudoMesh")->setChecked(d.show_pseudo_mesh);
  action("actionOnionSkin")->setChecked(d.onion_skin);
  action("actionSkeletonInFront")->setChecked(d.skeleton_in_front);
  action("actionRefineSurface")->setChecked(doc_->refine_surface());
  const bool camera = doc_->mouse_mode() == MouseMode::Camera;
  const bool rotate = doc_->mouse_mode() == MouseMode::Rotate;
  action(camera ? "actionModeCamera" : rotate ? "actionModeRotate" : "actionModePoint")->setChecked(true);
  action("actionRotateTool")->setChecked(rotate);
  action("actionAutoKey")->setChecked(doc_->auto_key());
  const char* axis_names[] = {"actionAxisFree", "actionAxisX", "actionAxisY", "actionAxisZ"};
  action(QLatin1String(axis_names[static_cast<int>(doc_->axis())]))->setChecked(true);
  action(QLatin1String(kUpActions[static_cast<int>(doc_->up_axis())]))->setChecked(true);

  mode_label_->setText(camera   ? tr("Mouse: <b>Camera</b>")
                       : rotate ? tr("Mouse: <b style='color:#ffd23c'>Rotate</b>")
                                : tr("Mouse: <b style='color:#ff8a1e'>Point</b>"));
  mode_label_->setToolTip(tr("M switches between moving the camera and moving a control point"));
  axis_label_->setText(doc_->axis() == Axis::None ? tr("Axis: <b>Free</b> (view plane)")
                                                  : tr("Axis: <b>%1</b>").arg(to_string(doc_->axis())));
  axis_label_->setToolTip(tr("X / Y / Z constrain point movement; the active key again frees it"));

  action("actionEditMode")->setChecked(doc_->edit_mode());
  action("actionSnapToVolume")->setChecked(doc_->snap_to_volume());
  action("actionXMirror")->setChecked(doc_->x_mirror());
  action(QLatin1String(kForwardActions[doc_->forward_axis()]))->setChecked(true);
  edit_label_->setText(
      doc_->edit_mode()
          ? tr("<b style='color:#2a9d8f'>EDIT</b> skeleton%1").arg(doc_->snap_to_volume() ? tr(" · snap") : QString())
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

bool MainWindow::generate_gait_dialog() {
  if (!doc_->has_skeleton()) {
    prompts_->error(tr("No skeleton"), tr("A gait moves the legs of a skeleton: make one first (Skeleton menu)."));
    return false;
  }
  GaitDialog dialog(doc_, this);
  connect(&dialog, &GaitDialog::playRequested, this, [this] { action("actionPlayPause")->trigger(); });
  const bool ok = prompts_->gait_options(dialog);
  statusBar()->showMessage(ok ? tr("Gait generated: %1").arg(dialog.summary().section('\n', 0, 0))
                              : tr("Gait cancelled; the timeline is as it was"),
                           8000);
  return ok;
}

void MainWindow::update_mesh_info() {
  if (!doc_->has_mesh()) {
    info_label_->clear();
    return;
  }
  const QLocale loc;
  QString t = tr("%1 vertices · %2 triangles")
                  .arg(loc.toString(doc_->mesh().vertex_count()), loc.toString(doc_->mesh().face_count()));
  if (doc_->has_skeleton()) {
    t += tr(" · %1 joints · %2 control points")
             .arg(doc_->joint_count())
             .arg(static_cast<int>(doc_->handle_targets().size()));
    if (!doc_->rotations().empty()) t += tr(" · %1 rotated").arg(static_cast<int>(doc_->rotations().size()));
    int animated = 0;
    for (int k = 0; k < static_cast<int>(doc_->clip().tracks.size()); ++k) animated += doc_->joint_of_track(k) >= 0;
    if (animated > 0) t += tr(" · %1 animated").arg(animated);
  }
  // What lies outside the mesh stays in view (the status message of an edit is soon replaced).
  QString fit_tip;
  if (doc_->has_skeleton() && !doc_->skeleton_drag_active()) {
    const SkeletonFit& fit = doc_->skeleton_fit();
    if (!fit.ok()) {
      t += tr(" · <b style='color:#e63a2e'>%1 outside</b>")
               .arg(static_cast<int>(fit.joints_outside.size() + fit.bones_outside.size()));
      fit_tip = QString::fromStdString(fit.summary(doc_->skeleton())) + tr(" (drawn red in edit mode)");
    }
  }
  info_label_->setText(t);
  info_label_->setToolTip(fit_tip);
  sync_from_document();
}

// ---- files (the flows are FileController's) ----------------------------------------------------------------

void MainWindow::rebuild_recent_menu() {
  recent_menu_->clear();
  const QStringList list = files_->recent_files();
  for (int i = 0; i < list.size(); ++i) {
    const QString& path = list[i];
    QAction* a = recent_menu_->addAction(QStringLiteral("&%1 %2").arg((i + 1) % 10).arg(QFileInfo(path).fileName()));
    a->setToolTip(path);
    a->setStatusTip(path);
    connect(a, &QAction::triggered, this, [this, path] {
      if (!files_->open_file(path) && !QFileInfo::exists(path)) files_->forget_recent(path);
    });
  }
  if (!list.isEmpty()) {
    recent_menu_->addSeparator();
    recent_menu_->addAction(tr("Clear List"), this, [this] { files_->clear_recent(); });
  }
  recent_menu_->setEnabled(!list.isEmpty());
}

void MainWindow::read_settings() {
  QSettings s = settings();
  if (!restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray())) resize(1280, 800);
  restoreState(s.value(QStringLiteral("window/state")).toByteArray());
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
  s.setValue(QStringLiteral("lastDirectory"), files_->last_dir());
  const DisplaySettings& d = doc_->display();
  s.setValue(QStringLiteral("display/wireframe"), d.wireframe);
  s.setValue(QStringLiteral("display/grid"), d.show_grid);
  s.setValue(QStringLiteral("display/skeletonInFront"), d.skeleton_in_front);
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!files_->confirm_discard()) {
    e->ignore();
    return;
  }
  write_settings();
  files_->discard_recovery();  // a clean exit: nothing to recover next time
  e->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  if (e->mimeData()->hasUrls())
    for (const QUrl& u : e->mimeData()->urls())
      if (u.isLocalFile() &&
          (is_mesh_file(u.toLocalFile()) || is_skeleton_file(u.toLocalFile()) || is_project_file(u.toLocalFile()))) {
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

// ---- rig ----------------------------------------------------------------------------------------------

RigBuilder* MainWindow::rig_builder() const { return doc_->rig_controller().builder(); }

bool MainWindow::has_rig() const { return doc_->rig_in_use() != nullptr; }

void MainWindow::on_rig_build_started() {
  rig_progress_->setValue(0);
  rig_progress_->show();
  rig_cancel_->show();
  // The rig's progress bar says it all; a result just reported (the automatic skeleton's, a check's) stays.
  if (statusBar()->currentMessage().isEmpty()) statusBar()->showMessage(building_message(), 5000);
}

QString MainWindow::building_message() const { return tr("Building the rig… the window stays usable"); }

void MainWindow::on_rig_progress(double fraction, const QString& stage) {
  rig_progress_->setValue(static_cast<int>(fraction * 100.0 + 0.5));
  rig_progress_->setFormat(stage.isEmpty() ? tr("rig %p%") : tr("%1 %p%").arg(stage));
}

void MainWindow::on_rig_finished(double seconds) {
  rig_progress_->hide();
  rig_cancel_->hide();
  // Unless a result the user has yet to read is showing (the automatic skeleton's, a check's): the progress bar
  // going away says it too.
  const QString current = statusBar()->currentMessage();
  if (current.isEmpty() || current == building_message())
    statusBar()->showMessage(tr("Rig ready in %1 s (%2 weights per vertex) — drag a control point to pose")
                                 .arg(seconds, 0, 'f', 2)
                                 .arg(has_rig() ? doc_->rig_in_use()->options().weights.influences : 0),
                             8000);
}

void MainWindow::on_rig_stopped(const QString& text) {
  rig_progress_->hide();
  rig_cancel_->hide();
  if (!text.isEmpty()) statusBar()->showMessage(text, 10000);
}

// ---- skeleton edit mode / pseudo-mesh editing ------------------------------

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

}  // namespace zoo::ui
