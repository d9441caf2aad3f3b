#pragma once
// Internal: the weights sidecar's bytes, for save_project (which compares them with the file on disk before
// writing) beside the public write_weights_sidecar / read_weights_sidecar (zoo/project.h).
#include <cstdint>
#include <string>

#include "zoo/project.h"

namespace zoo::detail {

/// The sidecar file's content for `weights` (InvalidInput if they are invalid for their fingerprint).
std::string weights_sidecar_bytes(const CachedWeights& weights);
/// The checksum recorded at the end of sidecar bytes (what the project JSON records).
std::uint64_t weights_sidecar_checksum(const std::string& bytes);

}  // namespace zoo::detail
