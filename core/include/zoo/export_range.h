#pragma once
// What a written file can hold: every coordinate ZooWorld writes (glTF, FBX, OBJ / PLY / OFF, mesh sequences,
// .pc2) is finite and within ±kMaxExportMetres (after the unit scale). The files store float32, or are read
// back as float32 by most tools: beyond this a value, or a client's product of two, is no longer finite in
// float32. Far beyond any animal; a key or a handle target at 1e300 lands here instead of as ±Inf (or 1e300,
// which no float32 viewer can draw) in the file. validate_export_scene (export_scene.h) and the CLI's writers of
// posed geometry (`pose`, `deform`) refuse such a value, naming the frame and the joint, bone or vertex.
#include <Eigen/Core>
#include <string>

namespace zoo {

/// Largest |coordinate| in metres an export holds.
inline constexpr double kMaxExportMetres = 1e15;

/// The first row of `values` (n by k, in units of metres_per_unit) holding a coordinate that is not finite or
/// beyond ±kMaxExportMetres; -1 if none. A unit below a metre never lifts the bound (the scale is at least 1).
Eigen::Index first_row_beyond_export_range(const Eigen::Ref<const Eigen::MatrixXd>& values, double metres_per_unit);

/// Why `row` of `values` is beyond the range, for a message after the item's name: "is not finite" or
/// "reaches 1e+300 m, beyond the ±1e15 m that a file can hold as finite float32".
std::string export_range_fault(const Eigen::Ref<const Eigen::MatrixXd>& values, Eigen::Index row,
                               double metres_per_unit);

/// InvalidInput "WHAT FAULT" (export_range_fault of the first row beyond the range) unless every row is within it.
void check_export_range(const Eigen::Ref<const Eigen::MatrixXd>& values, double metres_per_unit,
                        const std::string& what);

}  // namespace zoo
