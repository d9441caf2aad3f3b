#include "zoo/point_cache_export.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>

#include "zoo/atomic_file.h"
#include "zoo/error.h"
#include "zoo/mesh_io.h"

namespace zoo {
namespace {
template <class T>
void put(std::string& out, T v) {  // little-endian (x86, ARM little-endian: the host order)
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}
}  // namespace

std::string point_cache_bytes(const std::vector<Points>& frames, double start) {
  if (frames.empty()) throw InvalidInput("point cache: no frame to write");
  const Eigen::Index n = frames.front().rows();
  std::string out;
  out.reserve(32 + frames.size() * static_cast<size_t>(n) * 12);
  out.append("POINTCACHE2", 11);
  out.push_back('\0');
  put<std::int32_t>(out, 1);
  put<std::int32_t>(out, static_cast<std::int32_t>(n));
  put<float>(out, static_cast<float>(start));
  put<float>(out, 1.0f);
  put<std::int32_t>(out, static_cast<std::int32_t>(frames.size()));
  for (size_t k = 0; k < frames.size(); ++k) {
    if (frames[k].rows() != n)
      throw InvalidInput("point cache: frame " + std::to_string(k) + " has " + std::to_string(frames[k].rows()) +
                         " points, frame 0 has " + std::to_string(n));
    for (Eigen::Index i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) {
        const double v = frames[k](i, c);
        if (!std::isfinite(v))
          throw InvalidInput("point cache: point " + std::to_string(i) + " of frame " + std::to_string(k) +
                             " is not finite");
        put<float>(out, static_cast<float>(v));
      }
  }
  return out;
}

std::vector<std::string> write_point_cache(const std::string& path, const ExportScene& scene,
                                           const ProgressCallback& progress) {
  if (mesh_file_extension(path) != "pc2") throw InvalidInput("point cache: " + path + " does not end in .pc2");
  validate_export_scene(scene);
  std::vector<Points> frames;
  frames.reserve(static_cast<size_t>(scene.frame_count()));
  for (int k = 0; k < scene.frame_count(); ++k) {
    report_progress(progress, 0.8 * k / std::max(1, scene.frame_count()), "point cache");
    frames.push_back(scene.baked_vertices.empty() ? skin_frame_lbs(scene, k) : scene.baked_vertices[k]);
  }
  const std::string bytes = point_cache_bytes(frames, scene.first_frame);
  report_progress(progress, 0.9, "writing");
  const std::string obj = (std::filesystem::path(path).replace_extension(".obj")).string();
  write_mesh(obj, Mesh{scene.V, scene.F});
  write_file_atomically(path, bytes);
  report_progress(progress, 1.0, "done");
  return {obj, path};
}

}  // namespace zoo
