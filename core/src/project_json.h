#pragma once
// Internal: the project's JSON form (docs/project_format.md) apart from the files: what load_project reads
// from the parsed root object and what format_project_json writes, and the names of the enums in the file.
#include <nlohmann/json.hpp>

#include <string>

#include "zoo/project.h"

namespace zoo::detail {

constexpr const char* kProjectFormatName = "zooworld-project";

/// "bone-heat" / "imported".
const char* weights_source_name(WeightsSource s);
/// "spokes" / "spokes-and-rims".
const char* arap_energy_name(ArapEnergy e);

/// A project read from its JSON, with what its "weights" object says about the sidecar.
struct ProjectJson {
  Project project;             ///< weights absent: the sidecar is read by load_project
  std::string cache_name;      ///< the sidecar's file name; empty: none recorded
  std::string cache_checksum;  ///< its recorded checksum (16 hex digits); empty: none recorded
};

/// Validates and reads a parsed project file (see load_project for the errors).
/// @param[in] root  the file's JSON value
/// @param[in] path  the project file (messages; relative mesh paths are resolved against its folder)
ProjectJson project_from_json(const nlohmann::json& root, const std::string& path, const ProjectLoadOptions& options);

}  // namespace zoo::detail
