// The main window without a display (offscreen): title and modified mark, menus, errors as dialogs that
// leave the document unchanged, the unsaved-changes question, recent files, settings.
#include <gtest/gtest.h>

#include <QAction>
#include <functional>
#include <map>
#include <QApplication>
#include <QCloseEvent>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMimeData>
#include <QTest>
#include <QTableWidget>
#include <QUrl>
#include <QSettings>
#include <QStandardItemModel>
#include <QTreeView>
#include <QUndoStack>

#include "ui_test_support.h"
#include "zoo/project.h"
#include "zoo/ui/document.h"
#include "zoo/ui/joint_tree.h"
#include "zoo/ui/key_bindings.h"
#include "zoo/ui/main_window.h"
#include "zoo/ui/graph_editor.h"
#include "zoo/ui/timeline.h"

namespace zoo::ui {
namespace {

struct Recorder {
  QStringList titles, texts;
  void install(MainWindow& w) {
    test::scripted(w).on_error = ([this](const QString& t, const QString& m) {
      titles << t;
      texts << m;
    });
    test::scripted(w).on_unsaved = ([this](const QString&) {
      ++asked;
      return UnsavedAnswer::Discard;
    });
  }
  int asked = 0;
};

TEST(MainWindow, MenusHaveEveryEntryTheIssueAsksFor) {
  MainWindow w;
  QStringList menus;
  for (QAction* a : w.menuBar()->actions()) menus << a->text().remove('&');
  EXPECT_EQ(menus, QStringList({"File", "Edit", "Skeleton", "Pose", "Weights", "View", "Help"}));
  for (const char* name : {"actionSubdivideBone",
                           "actionDeleteSubtree",
                           "actionXMirror",
                           "actionSymmetrize",
                           "actionTemplateQuadruped",
                           "actionAutoSkeleton",
                           "actionCheckSkeleton",
                           "actionNewFromMesh",
                           "actionOpen",
                           "actionSave",
                           "actionSaveAs",
                           "actionImportSkeleton",
                           "actionExport",
                           "actionQuit",
                           "actionUndo",
                           "actionRedo",
                           "actionShowSurface",
                           "actionTransparent",
                           "actionWireframe",
                           "actionFrameAll",
                           "actionShortcuts",
                           "actionAbout",
                           "actionRotateTool",
                           "actionCopyPose",
                           "actionPastePose",
                           "actionPastePoseMirrored",
                           "actionResetSelectedPose",
                           "actionResetAllPose",
                           "actionSelectMirror",
                           "actionAutoKey",
                           "actionOnionSkin",
                           "actionOnionSettings",
                           "actionWeightPaint",
                           "actionLockBone",
                           "actionWeightNormalize",
                           "actionWeightLimit",
                           "actionWeightClean",
                           "actionWeightSmooth",
                           "actionWeightMirror",
                           "actionWeightRecompute",
                           "actionImportWeights",
                           "actionExportWeights"})
    EXPECT_NE(w.action(name), nullptr) << name;
  EXPECT_NE(w.findChild<QMenu*>("menuRecent"), nullptr);
  QAction* exp = w.action("actionExport");
  EXPECT_TRUE(exp->isEnabled());  // File > Export… (ui_export_test.cpp tests what it does)
  EXPECT_EQ(exp->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_E));
  EXPECT_TRUE(exp->toolTip().contains("glTF")) << exp->toolTip().toStdString();
  EXPECT_EQ(w.action("actionShowSurface")->shortcut(), QKeySequence(Qt::Key_B));
  EXPECT_EQ(w.action("actionTransparent")->shortcut(), QKeySequence(Qt::Key_T));
  EXPECT_EQ(w.action("actionAddHandle")->shortcut(), QKeySequence(Qt::Key_C));
  EXPECT_EQ(w.action("actionRemoveHandle")->shortcut(), QKeySequence(Qt::Key_R));
  EXPECT_EQ(w.action("actionToggleMode")->shortcut(), QKeySequence(Qt::Key_M));
  EXPECT_EQ(w.action("actionAxisX")->shortcut(), QKeySequence(Qt::Key_X));
}

TEST(MainWindow, TitleShowsTheNameAndAStarWhenModified) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  MainWindow w;
  Recorder r;
  r.install(w);
  ASSERT_TRUE(w.open_file(QString::fromStdString(zoo::test::zoo_mesh("cow"))));
  EXPECT_EQ(w.windowTitle(), "cow.off[*] — ZooWorld");
  EXPECT_FALSE(w.isWindowModified());
  w.document()->set_up_axis(UpAxis::Z);
  EXPECT_TRUE(w.isWindowModified());
  w.document()->undo_stack()->undo();
  EXPECT_FALSE(w.isWindowModified());
  EXPECT_TRUE(r.texts.isEmpty());
  EXPECT_TRUE(w.findChild<QLabel*>("infoLabel")->text().contains("2,904 vertices"))
      << w.findChild<QLabel*>("infoLabel")->text().toStdString();
}

TEST(MainWindow, ABrokenFileShowsADialogNamingTheProblemAndChangesNothing) {
  zoo::test::TempDir dir;
  MainWindow w;
  Recorder r;
  r.install(w);
  test::load_pillar(*w.document());
  w.document()->add_handle(3);
  const int steps = w.document()->undo_stack()->count();
  const std::string bad_mesh = dir.file("bad.off");
  zoo::test::write_file(bad_mesh, "OFF\n2 1 0\n0 0 0\n1 1 1\n3 0 1 5\n");
  EXPECT_FALSE(w.open_mesh(QString::fromStdString(bad_mesh)));
  ASSERT_EQ(r.texts.size(), 1);
  EXPECT_EQ(r.titles[0], "Cannot open mesh");
  EXPECT_TRUE(r.texts[0].contains("bad.off")) << r.texts[0].toStdString();
  const std::string bad_skel = dir.file("bad.txt");
  zoo::test::write_file(bad_skel, "0 root 0 0 0\n1 root 0 0 1 root\n");
  EXPECT_FALSE(w.open_file(QString::fromStdString(bad_skel)));
  ASSERT_EQ(r.texts.size(), 2);
  EXPECT_EQ(r.titles[1], "Cannot import skeleton");
  EXPECT_TRUE(r.texts[1].contains("bad.txt:2")) << r.texts[1].toStdString();
  EXPECT_EQ(r.asked, 0);  // the question comes only once a new file was read and checked: never for a broken one
  EXPECT_EQ(w.document()->joint_count(), 5);
  EXPECT_TRUE(w.document()->is_handle(3));
  EXPECT_EQ(w.document()->undo_stack()->count(), steps);
}

TEST(MainWindow, ImportSkeletonFillsTheJointTreeAndIsOneUndoStep) {
  zoo::test::TempDir dir;
  MainWindow w;
  Recorder r;
  r.install(w);
  test::load_pillar(*w.document(), false);
  const std::string skel = dir.file("pillar.txt");
  zoo::test::write_file(skel, test::pillar_skeleton_text());
  ASSERT_TRUE(w.import_skeleton(QString::fromStdString(skel))) << r.texts.join("\n").toStdString();
  JointTreePanel* tree = w.joint_panel();
  ASSERT_EQ(tree->model()->rowCount(), 1);  // the root
  EXPECT_EQ(tree->item_of_joint(0)->text(), "root");
  EXPECT_EQ(tree->item_of_joint(3)->parent(), tree->item_of_joint(2));
  EXPECT_EQ(tree->item_of_joint(4)->parent(), tree->item_of_joint(2));
  EXPECT_TRUE(w.isWindowModified());
  w.document()->undo_stack()->undo();
  EXPECT_EQ(tree->model()->rowCount(), 0);
}

TEST(MainWindow, JointTreeAndDocumentSelectionStayInSync) {
  MainWindow w;
  test::load_pillar(*w.document());
  JointTreePanel* tree = w.joint_panel();
  w.document()->set_selected_joint(3);
  EXPECT_EQ(tree->current_joint(), 3);
  tree->view()->selectionModel()->select(tree->item_of_joint(1)->index(),
                                         QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  EXPECT_EQ(w.document()->selected_joint(), 1);
  w.document()->set_selected_joint(-1);
  EXPECT_EQ(tree->current_joint(), -1);
  w.document()->set_selected_joint(4);
  w.document()->add_handle(4);
  EXPECT_EQ(tree->model()->itemFromIndex(tree->item_of_joint(4)->index().siblingAtColumn(1))->text(), "●");
  w.document()->undo_stack()->undo();
  EXPECT_EQ(tree->model()->itemFromIndex(tree->item_of_joint(4)->index().siblingAtColumn(1))->text(), "");
}

TEST(MainWindow, ClosingWithUnsavedChangesAsks) {
  MainWindow w;
  test::load_pillar(*w.document());
  int asked = 0;
  test::scripted(w).on_unsaved = ([&](const QString& text) {
    ++asked;
    EXPECT_TRUE(text.contains("unsaved"));
    return UnsavedAnswer::Cancel;
  });
  QCloseEvent clean;
  QApplication::sendEvent(&w, &clean);
  EXPECT_TRUE(clean.isAccepted());  // nothing to lose: no question
  EXPECT_EQ(asked, 0);
  w.document()->add_handle(2);
  QCloseEvent dirty;
  QApplication::sendEvent(&w, &dirty);
  EXPECT_FALSE(dirty.isAccepted());
  EXPECT_EQ(asked, 1);
  test::scripted(w).on_unsaved = ([&](const QString&) {
    ++asked;
    return UnsavedAnswer::Discard;
  });
  QCloseEvent discard;
  QApplication::sendEvent(&w, &discard);
  EXPECT_TRUE(discard.isAccepted());
  EXPECT_EQ(asked, 2);
}

TEST(MainWindow, OpeningAnotherMeshOverUnsavedChangesAsksAndCancelKeepsTheDocument) {
  ZOO_REQUIRE_ZOO_MESH("pig");
  MainWindow w;
  test::load_pillar(*w.document());
  w.document()->add_handle(1);
  test::scripted(w).on_unsaved = ([](const QString&) { return UnsavedAnswer::Cancel; });
  EXPECT_FALSE(w.open_file(QString::fromStdString(zoo::test::zoo_mesh("pig"))));
  EXPECT_TRUE(w.document()->is_handle(1));
  test::scripted(w).on_unsaved = ([](const QString&) { return UnsavedAnswer::Discard; });
  EXPECT_TRUE(w.open_file(QString::fromStdString(zoo::test::zoo_mesh("pig"))));
  EXPECT_EQ(w.document()->mesh().vertex_count(), 468);
  EXPECT_FALSE(w.document()->has_skeleton());
}

// The unsaved-changes question comes only once the new file was read and checked (a broken file is an error
// and no question), says what changed, and its Save saves before the new file replaces the document.
TEST(MainWindow, TheUnsavedChangesQuestionComesAfterTheNewFileIsCheckedSaysWhatChangedAndCanSave) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  ZOO_REQUIRE_ZOO_MESH("pig");
  zoo::test::TempDir dir;
  MainWindow w;
  test::ScriptedPrompts& p = test::scripted(w);
  ASSERT_TRUE(w.open_mesh(QString::fromStdString(zoo::test::zoo_mesh("cow"))));
  const std::string skel = dir.file("cow_skeleton.txt");
  zoo::test::write_file(skel, "0 hips 0 0.2 0\n1 head 0.3 0.3 0 hips\n");
  ASSERT_TRUE(w.import_skeleton(QString::fromStdString(skel)));
  w.document()->set_selected_joint(1);
  ASSERT_TRUE(w.document()->add_handle(1));
  const std::string broken = dir.file("broken.off");
  zoo::test::write_file(broken, "OFF\n3 1 0\n0 0 0\n");
  EXPECT_FALSE(w.open_file(QString::fromStdString(broken)));
  EXPECT_TRUE(p.unsaved_texts.isEmpty()) << "asked before the file was checked";
  ASSERT_EQ(p.error_texts.size(), 1);
  EXPECT_TRUE(p.error_texts[0].contains("broken.off")) << p.error_texts[0].toStdString();
  EXPECT_TRUE(w.document()->is_handle(1));

  const std::string saved = dir.file("cow.zoo");
  p.on_unsaved = [](const QString&) { return UnsavedAnswer::Save; };
  p.on_save_path = [&](const QString&) { return QString::fromStdString(saved); };
  EXPECT_TRUE(w.open_file(QString::fromStdString(zoo::test::zoo_mesh("pig"))));
  ASSERT_EQ(p.unsaved_texts.size(), 1);
  EXPECT_TRUE(p.unsaved_texts[0].contains("pose")) << p.unsaved_texts[0].toStdString();
  EXPECT_TRUE(p.unsaved_texts[0].contains("skeleton")) << p.unsaved_texts[0].toStdString();
  EXPECT_FALSE(p.unsaved_texts[0].contains("keys")) << p.unsaved_texts[0].toStdString();
  EXPECT_EQ(w.document()->mesh().vertex_count(), 468);  // the pig
  const Project back = load_project(saved);
  EXPECT_EQ(back.skeleton.joint_count(), 2);
  EXPECT_EQ(back.handles.size(), 1u);
}

TEST(MainWindow, RecentFilesAndSettingsPersist) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  ZOO_REQUIRE_ZOO_MESH("pig");
  QSettings(QStringLiteral("ZooWorld"), QStringLiteral("ZooWorld")).clear();
  {
    MainWindow w;
    ASSERT_TRUE(w.open_file(QString::fromStdString(zoo::test::zoo_mesh("cow"))));
    ASSERT_TRUE(w.open_file(QString::fromStdString(zoo::test::zoo_mesh("pig"))));
    ASSERT_TRUE(w.open_file(QString::fromStdString(zoo::test::zoo_mesh("cow"))));
    const QStringList recent = w.recent_files();
    ASSERT_EQ(recent.size(), 2);
    EXPECT_TRUE(recent[0].endsWith("cow.off"));
    EXPECT_TRUE(recent[1].endsWith("pig.off"));
    QMenu* menu = w.findChild<QMenu*>("menuRecent");
    EXPECT_TRUE(menu->isEnabled());
    EXPECT_TRUE(menu->actions().at(0)->text().contains("cow.off"));
    w.document()->toggle_wireframe();
    w.resize(900, 700);
    w.close();
  }
  MainWindow again;
  EXPECT_EQ(again.recent_files().size(), 2);
  EXPECT_TRUE(again.document()->display().wireframe);  // a preference, restored
  EXPECT_EQ(again.size(), QSize(900, 700));
}

TEST(MainWindow, DroppingAMeshAndASkeletonOpensBoth) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  zoo::test::TempDir dir;
  const std::string skel = dir.file("cow_skeleton.txt");
  // A tiny skeleton inside the cow's bounding box (the cow is about 1 unit long).
  zoo::test::write_file(skel, "0 hips 0 0.2 0\n1 head 0.3 0.3 0 hips\n");
  MainWindow w;
  Recorder r;
  r.install(w);
  QMimeData mime;
  mime.setUrls({QUrl::fromLocalFile(QString::fromStdString(zoo::test::zoo_mesh("cow"))),
                QUrl::fromLocalFile(QString::fromStdString(skel)), QUrl(QStringLiteral("https://example.com/x.off"))});
  QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&w, &enter);
  EXPECT_TRUE(enter.isAccepted());
  QDropEvent drop(QPointF(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&w, &drop);
  EXPECT_TRUE(r.texts.isEmpty()) << r.texts.join("\n").toStdString();
  EXPECT_EQ(w.document()->mesh().vertex_count(), 2904);
  EXPECT_EQ(w.document()->joint_count(), 2);
  QMimeData text;
  text.setUrls({QUrl::fromLocalFile(QStringLiteral("/tmp/notes.docx"))});
  QDragEnterEvent reject(QPoint(10, 10), Qt::CopyAction, &text, Qt::LeftButton, Qt::NoModifier);
  reject.setAccepted(false);
  QApplication::sendEvent(&w, &reject);
  EXPECT_FALSE(reject.isAccepted());
}

TEST(MainWindow, TheShortcutsDialogListsEveryKey) {
  MainWindow w;
  w.action("actionShortcuts")->trigger();
  auto* table = w.findChild<QTableWidget*>("ShortcutsTable");
  ASSERT_NE(table, nullptr);
  EXPECT_EQ(table->rowCount(), static_cast<int>(key_bindings().size()));
  QStringList inputs;
  for (int r = 0; r < table->rowCount(); ++r) inputs << table->item(r, 0)->text();
  for (const char* k : {"B", "C", "M", "R", "T", "X / Y / Z", "F", "Ctrl+Z"}) EXPECT_TRUE(inputs.contains(k)) << k;
}

// The menus come from the key table: every action with a menu path is in that menu, none twice, and each
// menu entry's text is unique (View once listed "Pseudo Mesh" twice: the toggle and the panel).
TEST(MainWindow, TheMenusAreTheKeyTablesAndListEachEntryOnce) {
  MainWindow w;
  std::map<QString, QMenu*> menus;
  std::function<void(QMenu*, const QString&)> walk = [&](QMenu* m, const QString& path) {
    menus[path] = m;
    QStringList texts;
    for (QAction* a : m->actions()) {
      if (a->isSeparator()) continue;
      const QString t = a->text().remove(QLatin1Char('&'));
      EXPECT_FALSE(texts.contains(t)) << path.toStdString() << ": " << t.toStdString();
      texts << t;
      if (a->menu()) walk(a->menu(), path + QLatin1Char('/') + a->menu()->title());
    }
  };
  for (QAction* a : w.menuBar()->actions()) walk(a->menu(), a->menu()->title());
  for (const ActionSpec& spec : action_table()) {
    if (!spec.menu) continue;
    ASSERT_TRUE(menus.count(QString::fromUtf8(spec.menu))) << spec.menu;
    EXPECT_TRUE(menus[QString::fromUtf8(spec.menu)]->actions().contains(w.action(QLatin1String(spec.id)))) << spec.id;
  }
}

TEST(MainWindow, WithNoFileTheTimelineAndGraphPaint) {
  // zooworld with no argument: no mesh, no skeleton, an empty clip. The timeline's views paint (the dope
  // sheet asks which tracks are unkeyed, which measures the mesh: it crashed on the empty one).
  MainWindow w;
  ASSERT_FALSE(w.document()->has_mesh());
  EXPECT_TRUE(w.document()->unkeyed_tracks().empty());
  TimelineView dope(w.document());
  dope.resize(800, 200);
  EXPECT_FALSE(dope.grab().toImage().isNull());
  GraphView graph(w.document());
  graph.resize(800, 200);
  EXPECT_FALSE(graph.grab().toImage().isNull());
}

TEST(MainWindow, StatusBarShowsModeAndAxis) {
  MainWindow w;
  test::load_pillar(*w.document());
  QLabel* mode = w.findChild<QLabel*>("modeLabel");
  QLabel* axis = w.findChild<QLabel*>("axisLabel");
  EXPECT_TRUE(mode->text().contains("Camera"));
  EXPECT_TRUE(axis->text().contains("Free"));
  w.document()->toggle_mouse_mode();
  w.document()->toggle_axis(Axis::Y);
  EXPECT_TRUE(mode->text().contains("Point"));
  EXPECT_TRUE(axis->text().contains("<b>Y</b>"));
  EXPECT_TRUE(w.action("actionModePoint")->isChecked());
  EXPECT_TRUE(w.action("actionAxisY")->isChecked());
}

}  // namespace
}  // namespace zoo::ui
