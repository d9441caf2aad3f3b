#pragma once
// Points inside a mesh's volume: the inside test and centring a joint in a limb's cross-section, used to place
// template and automatic skeleton joints (skeleton_template.h, auto_skeleton.h).
//
// inside_volume: ray parity along five fixed skew directions, majority vote (a ray grazing an edge, or
// leaving through a small hole of an open mesh, miscounts; the others outvote it).
// Inside intervals along a line: the crossings of the whole line (from outside the bounding box) paired in
// order, (1st, 2nd), (3rd, 4th), ... — parity, so the result does not depend on the triangles' orientation.
#include <limits>
#include <optional>
#include <utility>

#include "zoo/mesh.h"
#include "zoo/mesh_raycast.h"

namespace zoo {

/// True if p lies inside the (closed) mesh of `caster`.
bool inside_volume(const MeshRayCaster& caster, const Vec3& p);

/// The inside interval [t0, t1] of the line p + t·d (d unit) that contains t = 0, else the nearest one
/// (smallest distance from t = 0); nullopt when the line never enters the mesh.
std::optional<std::pair<double, double>> inside_interval(const MeshRayCaster& caster, const Vec3& p, const Vec3& d);

/// Moves p to the middle of the mesh's cross-section through p perpendicular to `axis` (the limb's direction):
/// alternately along two directions perpendicular to axis, p goes to the middle of its inside interval
/// (or of the nearest one when p is outside), `rounds` times. A line that never enters leaves p as is.
/// A move longer than `max_move` along one direction is not made, nor one to the middle of an interval longer
/// than `max_chord` (that section is another part's: the torso across a limb's root, not the limb's own).
/// `reference` (e.g. the up direction) fixes the two directions: axis × reference and the one perpendicular to
/// both, so a rotated mesh (with its reference rotated) is centred to the rotated point; where it is zero or
/// about parallel to the axis, a coordinate axis is used instead (a result that depends on the mesh's frame).
Vec3 centre_in_cross_section(const MeshRayCaster& caster, const Vec3& p, const Vec3& axis, int rounds = 2,
                             double max_move = std::numeric_limits<double>::infinity(),
                             double max_chord = std::numeric_limits<double>::infinity(),
                             const Vec3& reference = Vec3::Zero());

/// centre_in_cross_section, then, if p is still outside, the nearest inside point found along 26 directions
/// (the middle of the nearest inside interval along each, within `max_move`); p itself if none.
Vec3 snap_inside(const MeshRayCaster& caster, const Vec3& p, const Vec3& axis,
                 double max_move = std::numeric_limits<double>::infinity(), const Vec3& reference = Vec3::Zero());

}  // namespace zoo
