// FBX 7.x binary export: check the scene, plan it (fbx_plan.h), then write the sections in file order
// (fbx_sections.h) with the binary record writer (zoo/fbx_binary.h).
#include "zoo/fbx_export.h"

#include "fbx_plan.h"
#include "fbx_sections.h"
#include "zoo/fbx_binary.h"

namespace zoo {

using fbx::FbxBinaryWriter;
using namespace fbx::detail;

std::string fbx_bytes(const ExportScene& scene, const FbxExportOptions& options, const ProgressCallback& progress) {
  report_progress(progress, 0.0, "checking");
  check_fbx_limits(scene);
  Plan p(scene);
  plan_names(p);
  plan_ids(p);
  plan_skin(p);
  plan_animation(p, progress);  // also the bind-pose locals the models need

  fbx::WriterOptions wo;
  wo.version = options.version;
  wo.compress_arrays = options.compress_arrays;
  FbxBinaryWriter w(wo);
  report_progress(progress, 0.3, "header");
  write_header(w, p, options.version);
  write_global_settings(w, p);
  write_documents(w, p);
  write_definitions(w, p);
  w.begin("Objects");
  write_geometry(w, p, progress);
  write_models(w, p);
  write_skin(w, p, progress);
  report_progress(progress, 0.85, "animation curves");
  write_animation(w, p);
  w.end();
  write_connections(w, p);
  write_takes(w, p);
  return w.finish();
}

void write_fbx(const std::string& path, const ExportScene& scene, const FbxExportOptions& options,
               const ProgressCallback& progress) {
  std::string bytes = fbx_bytes(scene, options, progress);
  report_progress(progress, 0.95, "writing");
  fbx::write_file_atomically(path, bytes);
  if (progress) progress(1.0, "done");  // the file is in place: a late "cancel" changes nothing
}

void write_fbx(const std::string& path, const ExportScene& scene, const ProgressCallback& progress) {
  write_fbx(path, scene, FbxExportOptions{}, progress);
}

}  // namespace zoo
