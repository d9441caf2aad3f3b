#pragma once
// Weight paint mode's mouse (Document::weight_paint_mode, Shift+W): a left drag on the surface paints the
// heat-mapped bone's weights with the document's brush settings (weight_paint_settings.h), one undo step per
// stroke (Document::begin_weight_stroke / weight_dab / end_weight_stroke); Esc during the stroke undoes it.
//
// Painting lands on the VISIBLE surface: the nearest crossing of the view ray with the posed surface (the
// rest surface's ray caster when nothing is posed, else a caster of the posed surface built once per pose, not
// during a stroke), turned into a rest-space point by the hit triangle's barycentric coordinates (the brush and
// the weights live on the rest mesh). A screen radius becomes a world radius at the hit's depth. Dabs are
// spaced a quarter radius apart along the drag. A press on a joint or off the surface goes to the camera tool
// (click-select, orbit); Alt+left orbits, middle / Shift+left pans, the wheel zooms.
//
// Hovering draws the brush circle (on the surface, around its normal) and tells the status bar the weight
// of the painted bone under the cursor (Viewport::brushStatus).
#include <QPointF>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "zoo/mesh.h"
#include "zoo/ui/viewport_tool.h"

namespace zoo {
class MeshRayCaster;
}

namespace zoo::ui {

/// Where the view ray through a pixel meets the visible surface.
struct SurfaceHit {
  Vec3 posed = Vec3::Zero();    ///< on the posed surface
  Vec3 rest = Vec3::Zero();     ///< the same surface point on the rest mesh
  Vec3 normal = Vec3::UnitZ();  ///< posed triangle normal, towards the camera
  int triangle = -1;
  int vertex = -1;          ///< the hit triangle's vertex nearest the hit
  double depth = 0;         ///< distance from the camera
  double radius_world = 0;  ///< the brush's world radius there
};

class WeightPaintTool final : public ViewportTool {
 public:
  explicit WeightPaintTool(Viewport* view);
  ~WeightPaintTool() override;
  const char* name() const override { return "weight paint"; }
  bool press(const ToolEvent& e) override;
  void move(const ToolEvent& e) override;
  void release(const ToolEvent& e) override;
  bool cancel() override;
  void abandon() override;

  /// The surface under pixel `p` (nullopt: off the surface, no mesh).
  std::optional<SurfaceHit> hit(const QPointF& p);
  /// Hover feedback in paint mode: the brush circle and the weight under the cursor.
  void hover(const QPointF& p);
  /// The cursor left the viewport / paint mode ended: no circle.
  void clear_hover();
  /// The brush circle as line segments (x y z r g b a per vertex), empty when none.
  const std::vector<float>& circle_lines() const { return circle_; }
  bool painting() const { return painting_; }
  /// Dabs of the current / last stroke (tests).
  int dabs() const { return dabs_; }
  /// The posed surface changed: its ray caster is rebuilt on the next hit (not during a stroke).
  void surface_changed() { caster_stale_ = true; }

 private:
  void dab_at(const QPointF& p);
  void update_circle(const std::optional<SurfaceHit>& h);
  void report(const std::optional<SurfaceHit>& h);
  const MeshRayCaster* caster();

  bool painting_ = false;
  int dabs_ = 0;
  QPointF last_dab_;
  std::vector<float> circle_;
  std::unique_ptr<MeshRayCaster> posed_caster_;
  bool caster_stale_ = true, posed_is_rest_ = true;
  std::uint64_t caster_mesh_ = ~0ull;
};

}  // namespace zoo::ui
