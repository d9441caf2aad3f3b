// Document: the rig of its rest state (rig_controller.h): what a build is made from, the installed rig's
// arrival, and pseudo-mesh edits reaching the rig.
#include "zoo/error.h"
#include "zoo/project.h"
#include "zoo/ui/document.h"
#include "zoo/ui/rig_controller.h"

namespace zoo::ui {

std::uint64_t Document::rig_generation() const { return rig_->generation(); }

const Rig* Document::rig_in_use() const { return rig_->rig(); }

void Document::on_rig_changed() {
  sync_weights_to_rig(nullptr);  // a rig built before the last weight edit takes the edited weights
  ++weights_generation_;
  // An animated document shows its current frame as bake() poses it; otherwise the targets' pose.
  solve_current(!clip_.tracks.empty());
  Q_EMIT changed({DocumentChange::Pose | DocumentChange::Weights, true, -1});
}

void Document::build_rig(bool force) {
  if (!has_mesh() || !skeleton_ || skeleton_->bone_count() == 0) {
    rig_->cancel_build();
    return;
  }
  if (!force && rig_->has_rig()) return;
  // zoo::rig_from_project with the document's settings and its mesh in memory (no file read); Rebuild Rig
  // (force) computes the weights again instead of taking the project's cached ones.
  Project p = rig_project();
  if (force) p.weights.reset();
  rig_->build([p = std::move(p), mesh = mesh_](const ProgressCallback& cb) { return rig_from_project(p, mesh, cb); });
}

bool Document::build_project_rig() {
  if (!project_ || !skeleton_ || skeleton_->bone_count() == 0) return false;
  // The rig with the project's pseudo-mesh settings and cached weights (bone heat only if they are stale).
  rig_->build([p = *project_](const ProgressCallback& cb) { return rig_from_project(p, cb); });
  return true;
}

void Document::refresh_pseudo_mesh() {
  if (!has_mesh() || !skeleton_ || skeleton_->bone_count() == 0) return;
  if (!rig_->has_rig()) {  // no rig yet (or one being built for other settings): build it with these
    build_rig();
    return;
  }
  try {
    // The skin weights do not depend on the pseudo mesh: the rig keeps its surface, weights and skinner and
    // takes the new pseudo mesh, so the P wireframe follows a drag live.
    const Project p = rig_project();
    rig_->set_pseudo_mesh(pseudo_mesh_from_project(p), rig_options_from_project(p).pseudo);
  } catch (const std::exception& e) {
    Q_EMIT message(tr("Pseudo mesh not rebuilt: %1").arg(QString::fromStdString(e.what())));
  }
}

}  // namespace zoo::ui
