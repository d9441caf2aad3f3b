#pragma once
// Internal: the project file's JSON layout: pretty printing with the key order of the (ordered) value,
// two-space indent, and small flat values (vectors, joints, handles, keys) on one line when they fit in 110
// columns, so that the file stays readable and diffs stay small.
#include <nlohmann/json.hpp>

#include <string>

#include "zoo/mesh.h"

namespace zoo::detail {

/// The text of `j` (no trailing newline). nlohmann::json::exception for a string that is not UTF-8.
std::string pretty_json(const nlohmann::ordered_json& j);
/// [x, y, z].
nlohmann::ordered_json vec3_json(const Vec3& v);

}  // namespace zoo::detail
