// Document: the view never goes blank without a reason (issue 15). After every solve the document checks
// what the view is asked to draw — the rest mesh and skeleton, the handle targets and keys at the current
// frame, the posed surface and joints — against the range float32 drawing holds (zoo/ui/view_range.h). A
// pose that leaves it is replaced by the rest pose (as a non-finite one is); anything else is drawn as far
// as it can be and framed without the points beyond. The first fault found becomes view_warning(), shown
// over the view and sent once to the status bar.
#include <QString>
#include <cstdio>

#include "zoo/export_range.h"
#include "zoo/ui/document.h"
#include "zoo/ui/view_range.h"

namespace zoo::ui {
namespace {

QString number(double v) { return QString::number(v, 'g', 3); }

QString limit() { return number(kViewLimit); }

}  // namespace

bool Document::pose_out_of_view_range() const {
  return view_range(posed_joints_).beyond > 0 || view_range(posed_vertices_).beyond > 0;
}

QString Document::find_view_fault() const {
  const auto joint_name = [this](int j) { return QString::fromStdString(skeleton_->joint(j).name); };
  if (const ViewRangeReport r = view_range(mesh_.V); r.beyond > 0)
    return tr("%1 of %2 mesh vertices lie beyond ±%3 or are not finite (vertex %4 first): the view cannot draw "
              "them and frames the rest.")
        .arg(r.beyond)
        .arg(mesh_.vertex_count())
        .arg(limit())
        .arg(r.first);
  if (skeleton_)
    if (const ViewRangeReport r = view_range(skeleton_->positions()); r.beyond > 0)
      return tr("Joint '%1' lies beyond ±%2: the view cannot draw it and frames the rest.")
          .arg(joint_name(r.first), limit());
  const bool animated = !clip_.tracks.empty();
  const QString at = animated ? tr("Frame %1: ").arg(frame_) : QString();
  for (const auto& [j, p] : targets_)
    if (!in_view_range(p))
      return tr("%1the target of control point '%2' lies at (%3, %4, %5), beyond ±%6 that the view can draw: "
                "showing the rest pose.")
          .arg(at, joint_name(j), number(p.x()), number(p.y()), number(p.z()), limit());
  if (animated) {
    for (const auto& [j, p] : posing_targets())
      if (!in_view_range(p))
        return tr("%1the key of '%2' puts it at (%3, %4, %5), beyond ±%6 that the view can draw: showing the "
                  "rest pose.")
            .arg(at, joint_name(j), number(p.x()), number(p.y()), number(p.z()), limit());
    for (const AnimationTrack& t : clip_.tracks)
      for (const AnimationKey& k : t.keys)
        if (!in_view_range(k.position))
          return tr("The key of '%1' at frame %2 lies at (%3, %4, %5), beyond ±%6 that the view can draw: the "
                    "frames it reaches show the rest pose.")
              .arg(QString::fromStdString(t.joint), number(k.frame), number(k.position.x()), number(k.position.y()),
                   number(k.position.z()), limit());
  }
  if (pose_fell_back_)
    return tr("%1the pose leaves the range the view can draw (±%2) or is not finite: showing the rest pose.")
        .arg(at, limit());
  // Drawn, but an export would refuse it (validate_export_scene): say so before the user gets there.
  const double metres = project_ ? project_->metres_per_unit : 1.0;
  const ViewRangeReport rest = view_range(mesh_.V), posed = view_range(posed_vertices_);
  if (rest.largest * metres > kMaxExportMetres)
    return tr("The mesh reaches %1 units (vertex %2): the view draws it, but an export refuses coordinates "
              "beyond ±%3 m.")
        .arg(number(rest.largest))
        .arg(rest.largest_row)
        .arg(number(kMaxExportMetres));
  if (posed.largest * metres > kMaxExportMetres)
    return tr("%1the pose reaches %2 units (vertex %3): the view draws it, but an export refuses coordinates "
              "beyond ±%4 m.")
        .arg(at, number(posed.largest))
        .arg(posed.largest_row)
        .arg(number(kMaxExportMetres));
  return {};
}

void Document::check_view_range() {
  // A pose the view cannot draw: the rest pose instead (the warning says why).
  pose_fell_back_ = false;
  if (pose_out_of_view_range()) {
    posed_joints_ = skeleton_ ? skeleton_->positions() : Points(0, 3);
    posed_vertices_ = mesh_.V;
    last_stats_.surface_changed = true;
    pose_fell_back_ = true;
  }
  QString w = find_view_fault();
  if (!w.isEmpty()) w[0] = w[0].toUpper();  // "the target of ..." without a frame in front
  if (w == view_warning_) return;
  view_warning_ = std::move(w);
  if (!view_warning_.isEmpty()) Q_EMIT message(view_warning_);
}

}  // namespace zoo::ui
