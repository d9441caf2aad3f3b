#pragma once
// Scenes and helpers shared by the editor tests.
#include <QMessageBox>
#include <QString>
#include <QStringList>
#include <QUndoStack>
#include <cmath>

#include "support/test_support.h"
#include "zoo/primitives.h"
#include "zoo/skeleton.h"
#include "zoo/ui/document.h"
#include "zoo/ui/main_window.h"
#include "zoo/ui/pose_engine.h"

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

/// A test engine that deforms the whole surface: every vertex moves by the mean displacement of the
/// handles from their rest positions, weighted by its height (so the surface changes every frame).
class ShearEngine final : public PoseEngine {
 public:
  const char* name() const override { return "shear (test)"; }
  void rebuild(const Mesh& mesh, const Skeleton* skeleton, const ProgressCallback&) override {
    rest_ = mesh.V;
    joints_ = skeleton ? skeleton->positions() : Points(0, 3);
    ++rebuilds;
  }
  EngineStats solve(const HandleTargets& targets, Points& joints, Points& surface) override {
    ++solves;
    Vec3 d = Vec3::Zero();
    if (joints.rows() == joints_.rows()) {
      joints = joints_;
      for (const auto& [j, p] : targets) {
        joints.row(j) = p.transpose();
        d += p - joints_.row(j).transpose();
      }
      if (!targets.empty()) d /= double(targets.size());
    }
    if (surface.rows() == rest_.rows())
      for (int v = 0; v < rest_.rows(); ++v) surface.row(v) = rest_.row(v) + (rest_(v, 2) / 3.0) * d.transpose();
    EngineStats s;
    s.surface_changed = true;
    return s;
  }
  int rebuilds = 0, solves = 0;

 private:
  Points rest_, joints_;
};

/// A main window whose dialogs never block a test: error dialogs are collected (title, message) and
/// unsaved changes are discarded. Tests derive their own window fixtures from it.
struct QuietWindow {
  MainWindow w;
  QStringList titles, errors;
  QuietWindow() {
    w.set_error_handler([this](const QString& t, const QString& m) {
      titles << t;
      errors << m;
    });
    w.set_unsaved_changes_handler([](const QString&) { return QMessageBox::Discard; });
  }
  Document* doc() { return w.document(); }
};

}  // namespace zoo::ui::test
