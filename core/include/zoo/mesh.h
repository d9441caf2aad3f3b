#pragma once
// The triangle mesh every part of the core works on: libigl-style dense matrices.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace zoo {

using Vec3 = Eigen::Vector3d;
/// #V by 3 vertex positions (row-major: one vertex per row, contiguous xyz).
using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
/// #F by 3 vertex indices of counter-clockwise triangles (row-major).
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// Up axis of a mesh/project: any signed coordinate axis (meshes arrive in any orientation: the zoo's pig lies
/// with its legs along +Y, so its up is −Y). glTF and FBX exporters convert to what the format requires.
enum class UpAxis { Y, Z, NegY, NegZ, X, NegX };

/// The unit vector of an up axis (+Y, +Z, −Y, −Z, +X, −X).
Vec3 up_vector(UpAxis up);
/// The proper rotation R with R · up_vector(up) = +Y that moves the mesh's coordinates to Y-up: the identity
/// for Y, (x, y, z) → (x, z, −y) for Z, (x, −y, −z) for −Y, (x, −z, y) for −Z, (y, x, −z) for X and (y, −x, z)
/// for −X: chosen so that a glTF file (Y-up) and an FBX file (which declares its axes) of the same scene land
/// the same way round in Blender.
Eigen::Matrix3d rotation_to_y_up(UpAxis up);

struct Mesh {
  Points V;     ///< #V by 3 positions
  Triangles F;  ///< #F by 3 indices into V
  int vertex_count() const { return static_cast<int>(V.rows()); }
  int face_count() const { return static_cast<int>(F.rows()); }
};

/// Throws InvalidInput naming the first fault: empty mesh, non-finite coordinate (vertex index),
/// index out of range (face index), or a face using one vertex twice. `what` names the mesh in messages.
void validate_mesh(const Mesh& mesh, const std::string& what = "mesh");

/// Length of the diagonal of the axis-aligned bounding box (0 for an empty mesh).
double bounding_box_diagonal(const Points& V);

/// Per-vertex unit normals (area-weighted face normals; isolated/degenerate vertices get +Z).
Points vertex_normals(const Points& V, const Triangles& F);

}  // namespace zoo
