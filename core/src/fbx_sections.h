#pragma once
// Internal to the FBX exporter: the writers of the file's sections, in file order. The document-level ones
// (header, settings, definitions, takes) are in fbx_document.cpp, the Objects and Connections in
// fbx_objects.cpp.
#include <cstdint>

#include "fbx_plan.h"
#include "zoo/fbx_binary.h"
#include "zoo/progress.h"

namespace zoo::fbx::detail {

void write_header(FbxBinaryWriter& w, const Plan& p, std::uint32_t version);
void write_global_settings(FbxBinaryWriter& w, const Plan& p);
void write_documents(FbxBinaryWriter& w, const Plan& p);
/// Definitions: object counts per type and the property templates (Blender's).
void write_definitions(FbxBinaryWriter& w, const Plan& p);

// Inside "Objects":
void write_geometry(FbxBinaryWriter& w, const Plan& p, const ProgressCallback& progress);
/// The mesh model, the armature Null (if any), a LimbNode model and node attribute per bone.
void write_models(FbxBinaryWriter& w, const Plan& p);
/// The bind pose, the skin deformer and a cluster per bone.
void write_skin(FbxBinaryWriter& w, const Plan& p, const ProgressCallback& progress);
/// The animation stack, its layer, and per bone T / R / S curve nodes with one curve per channel.
void write_animation(FbxBinaryWriter& w, const Plan& p);

void write_connections(FbxBinaryWriter& w, const Plan& p);
void write_takes(FbxBinaryWriter& w, const Plan& p);

}  // namespace zoo::fbx::detail
