#pragma once
// Scenes and helpers shared by the editor tests.
#include <functional>
#include <memory>
#include <QImage>
#include <QSignalSpy>
#include <QString>
#include <QStringList>
#include <QUndoStack>
#include <cmath>

#include "support/test_support.h"
#include "zoo/primitives.h"
#include "zoo/skeleton.h"
#include "zoo/ui/document.h"
#include "zoo/ui/main_window.h"
#include "zoo/ui/rig_controller.h"
#include "zoo/ui/prompts.h"
#include "zoo/ui/rig_builder.h"

namespace zoo::ui::test {

/// A standing cylinder (radius 0.3, from z = 0 to z = 3) with an inner skeleton of 5 joints:
/// root → spine → chest → head, and chest → arm (a branch).
inline Mesh pillar_mesh() { return make_cylinder(0.3, 3.0, 24, 24); }

inline Skeleton pillar_skeleton() {
  return Skeleton({
      Joint{"root", Vec3(0, 0, 0.1), -1},
      Joint{"spine", Vec3(0, 0, 1.0), 0},
      Joint{"chest", Vec3(0, 0, 2.0), 1},
      Joint{"head", Vec3(0, 0, 2.9), 2},
      Joint{"arm", Vec3(0.2, 0, 2.3), 2},
  });
}

/// The same skeleton in the original's text format.
inline std::string pillar_skeleton_text() {
  return "node_name x y z previous_node_name\n"
         "0 root 0 0 0.1\n"
         "1 spine 0 0 1 root\n"
         "2 chest 0 0 2 spine\n"
         "3 head 0 0 2.9 chest\n"
         "4 arm 0.2 0 2.3 chest\n";
}

/// Document holding the pillar (Z up) and its skeleton, unmodified.
inline void load_pillar(Document& doc, bool with_skeleton = true) {
  doc.reset_to_mesh(pillar_mesh(), QString(), UpAxis::Z);
  if (with_skeleton) {
    doc.set_skeleton(pillar_skeleton());
    doc.undo_stack()->clear();  // as if opened with its skeleton: nothing to undo
  }
}

/// Records the document's change events (Document::changed) from its construction on.
struct ChangeSpy {
  explicit ChangeSpy(Document& doc) {
    QObject::connect(&doc, &Document::changed, &context, [this](const DocumentChange& c) { events.push_back(c); });
  }
  /// How many events carried `part`.
  int count(DocumentChange::Part part) const {
    int n = 0;
    for (const DocumentChange& c : events) n += c.has(part) ? 1 : 0;
    return n;
  }
  /// The events that carried `part`, in order.
  std::vector<DocumentChange> with(DocumentChange::Part part) const {
    std::vector<DocumentChange> out;
    for (const DocumentChange& c : events)
      if (c.has(part)) out.push_back(c);
    return out;
  }
  QObject context;  // the connection ends with the spy
  std::vector<DocumentChange> events;
};

/// Answers to every question a main window asks (prompts.h), set per test. The defaults never block:
/// errors are collected (and passed to on_error if set), unsaved changes discarded, file names and recovery
/// declined, the export dialog cancelled.
struct ScriptedPrompts final : Prompts {
  std::function<void(const QString& title, const QString& text)> on_error;
  std::function<UnsavedAnswer(const QString& text)> on_unsaved = [](const QString&) { return UnsavedAnswer::Discard; };
  std::function<QString(const QString& suggestion)> on_save_path = [](const QString&) { return QString(); };
  std::function<QString(const QString& suggestion)> on_export_skeleton_path = [](const QString&) { return QString(); };
  std::function<bool(const QString& text)> on_recover = [](const QString&) { return false; };
  std::function<bool(ExportDialog& dialog)> on_export = [](ExportDialog&) { return false; };
  std::function<bool(GaitDialog& dialog)> on_gait = [](GaitDialog&) { return false; };
  QStringList error_titles, error_texts, unsaved_texts;

  void error(const QString& title, const QString& text) override {
    error_titles << title;
    error_texts << text;
    if (on_error) on_error(title, text);
  }
  UnsavedAnswer unsaved_changes(const QString& text) override {
    unsaved_texts << text;
    return on_unsaved(text);
  }
  QString save_project_path(const QString& suggestion) override { return on_save_path(suggestion); }
  QString export_skeleton_path(const QString& suggestion) override { return on_export_skeleton_path(suggestion); }
  bool recover(const QString& text) override { return on_recover(text); }
  bool export_options(ExportDialog& dialog) override { return on_export(dialog); }
  bool gait_options(GaitDialog& dialog) override { return on_gait(dialog); }
};

/// The window's ScriptedPrompts, installed on first use.
inline ScriptedPrompts& scripted(MainWindow& w) {
  if (auto* p = dynamic_cast<ScriptedPrompts*>(&w.prompts())) return *p;
  auto p = std::make_unique<ScriptedPrompts>();
  ScriptedPrompts& r = *p;
  w.set_prompts(std::move(p));
  return r;
}

/// A main window whose dialogs never block a test: error dialogs are collected (title, message) and
/// unsaved changes are discarded. Tests derive their own window fixtures from it.
struct QuietWindow {
  MainWindow w;
  QStringList titles, errors;
  QuietWindow() {
    scripted(w).on_error = ([this](const QString& t, const QString& m) {
      titles << t;
      errors << m;
    });
    scripted(w).on_unsaved = ([](const QString&) { return UnsavedAnswer::Discard; });
  }
  Document* doc() { return w.document(); }
  /// Waits (up to 2 minutes) for the background rig build the document started.
  void wait_rig() {
    if (w.has_rig()) return;
    QSignalSpy done(w.rig_builder(), &RigBuilder::finished);
    ASSERT_TRUE(w.rig_builder()->running());
    ASSERT_TRUE(done.wait(120000));
    ASSERT_TRUE(w.has_rig());
  }
};

/// Share of pixels of `img` that differ from `background` by more than 24 (sum of channel differences); -1
/// when the sizes differ or an image is null.
inline double coverage(const QImage& img, const QImage& background) {
  if (img.size() != background.size() || img.isNull()) return -1;
  long long n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QRgb a = img.pixel(x, y), b = background.pixel(x, y);
      if (std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) + std::abs(qBlue(a) - qBlue(b)) > 24) ++n;
    }
  return double(n) / (double(img.width()) * img.height());
}

}  // namespace zoo::ui::test
