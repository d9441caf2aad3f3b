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

}  // namespace zoo
