#include "zoo/mesh.h"

#include <Eigen/Geometry>
#include <cmath>

#include "zoo/error.h"

namespace zoo {

void validate_mesh(const Mesh& mesh, const std::string& what) {
  if (mesh.V.rows() == 0) throw InvalidInput(what + ": has no vertices");
  if (mesh.F.rows() == 0) throw InvalidInput(what + ": has no triangles");
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) {
    if (!mesh.V.row(i).allFinite())
      throw InvalidInput(what + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
  }
  const int n = static_cast<int>(mesh.V.rows());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.F(f, k);
      if (v < 0 || v >= n)
        throw InvalidInput(what + ": triangle " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                           ", but there are only " + std::to_string(n) + " vertices");
    }
    if (mesh.F(f, 0) == mesh.F(f, 1) || mesh.F(f, 1) == mesh.F(f, 2) || mesh.F(f, 0) == mesh.F(f, 2))
      throw InvalidInput(what + ": triangle " + std::to_string(f) + " uses the same vertex twice");
  }
}

double bounding_box_diagonal(const Points& V) {
  if (V.rows() == 0) return 0.0;
  return (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
}

Points vertex_normals(const Points& V, const Triangles& F) {
  Points N = Points::Zero(V.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Vec3 a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const Vec3 n = (b - a).cross(c - a);  // length = 2 * area: area weighting
    for (int k = 0; k < 3; ++k) N.row(F(f, k)) += n.transpose();
  }
  for (Eigen::Index i = 0; i < N.rows(); ++i) {
    const double len = N.row(i).norm();
    if (len > 0 && std::isfinite(len))
      N.row(i) /= len;
    else
      N.row(i) = Vec3(0, 0, 1).transpose();
  }
  return N;
}

Vec3 up_vector(UpAxis up) {
  switch (up) {
    case UpAxis::Y: return Vec3::UnitY();
    case UpAxis::Z: return Vec3::UnitZ();
    case UpAxis::NegY: return -Vec3::UnitY();
    case UpAxis::NegZ: return -Vec3::UnitZ();
    case UpAxis::X: return Vec3::UnitX();
    case UpAxis::NegX: return -Vec3::UnitX();
  }
  return Vec3::UnitY();
}

Eigen::Matrix3d rotation_to_y_up(UpAxis up) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  switch (up) {
    case UpAxis::Y: break;
    case UpAxis::Z: R << 1, 0, 0, 0, 0, 1, 0, -1, 0; break;      // (x, y, z) -> (x, z, -y)
    case UpAxis::NegY: R << 1, 0, 0, 0, -1, 0, 0, 0, -1; break;  // (x, y, z) -> (x, -y, -z)
    case UpAxis::NegZ: R << 1, 0, 0, 0, 0, -1, 0, 1, 0; break;   // (x, y, z) -> (x, -z, y)
    case UpAxis::X: R << 0, 1, 0, 1, 0, 0, 0, 0, -1; break;      // (x, y, z) -> (y, x, -z)
    case UpAxis::NegX: R << 0, 1, 0, -1, 0, 0, 0, 0, 1; break;   // (x, y, z) -> (y, -x, z)
  }
  return R;
}

}  // namespace zoo
