// read_mesh / write_mesh (mesh_io.h): the format by extension, the file checks, and the dispatch to one
// reader or writer per format (mesh_io_off.cpp, _obj, _ply, _stl, _assimp, _write; shared pieces in
// mesh_io_common.cpp).
#include "zoo/mesh_io.h"

#include <cctype>
#include <filesystem>
#include <fstream>

#include "mesh_io_detail.h"
#include "zoo/atomic_file.h"
#include "zoo/error.h"

namespace zoo {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// Assimp formats not read: their Assimp readers do work unbounded by the file's size on damaged input (the
/// hostile-input corpus: a 60-byte .x announcing 99,999,999 vertices costs seconds of CPU).
bool is_refused_assimp_format(const std::string& ext) { return ext == "x"; }

bool is_own_format(const std::string& ext) { return ext == "off" || ext == "obj" || ext == "ply" || ext == "stl"; }

/// Writes `data` to `path` atomically (zoo/atomic_file.h), with the messages the mesh writers promise.
void write_atomically(const std::string& path, const std::string& data) {
  const fs::path target(path);
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw IoError(path + ": cannot write: directory '" + dir.string() + "' does not exist");
  if (fs::is_directory(target, ec)) throw IoError(path + ": cannot write: it is a directory");
  write_file_atomically(path, data);
}

}  // namespace

namespace detail {

Mesh parse_mesh_data(const std::string& path, const std::string& ext, std::string_view data, MeshReadReport& report) {
  if (ext == "off") return parse_off(path, data, report);
  if (ext == "obj") return parse_obj(path, data, report);
  if (ext == "ply") return parse_ply(path, data, report);
  if (ext == "stl") return parse_stl(path, data, report);
  throw InvalidInput(path + ": no in-memory reader for '." + shown(ext) + "'");
}

}  // namespace detail

std::string mesh_file_extension(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  return ext.size() > 1 ? lower(ext.substr(1)) : std::string();
}

bool can_read_mesh_extension(const std::string& extension) {
  const std::string e = lower(extension);
  return is_own_format(e) || (!is_refused_assimp_format(e) && detail::assimp_can_read(e));
}

Mesh read_mesh(const std::string& path, MeshReadReport* report_out) {
  const std::string ext = mesh_file_extension(path);
  detail::require_regular_file(path, "mesh file");
  MeshReadReport report;
  Mesh mesh;
  if (is_own_format(ext)) {
    mesh = detail::parse_mesh_data(path, ext, detail::read_text_file(path, "mesh file"), report);
  } else {
    if (is_refused_assimp_format(ext))
      throw InvalidInput(path +
                         ": DirectX .x files are not read (Assimp's .x reader does unbounded work on damaged "
                         "files); convert it to glTF, FBX or OBJ");
    if (!detail::assimp_can_read(ext))
      throw InvalidInput(path + ": unsupported mesh format '" +
                         (ext.empty() ? std::string("(no extension)") : "." + ext) +
                         "' (OFF, OBJ, PLY, STL, or a format Assimp reads: FBX, glTF, GLB, DAE, 3DS, ...)");
    {
      std::ifstream probe(path, std::ios::binary);
      if (!probe) throw IoError(path + ": cannot open mesh file for reading");
      if (probe.peek() == std::ifstream::traits_type::eof()) throw ParseError(path, 0, "empty file");
    }
    mesh = detail::read_assimp(path, report);
  }
  validate_mesh(mesh, path);
  if (report_out) *report_out = report;
  return mesh;
}

void write_mesh(const std::string& path, const Mesh& mesh, const MeshWriteOptions& options) {
  const std::string ext = mesh_file_extension(path);
  if (ext != "off" && ext != "obj" && ext != "ply")
    throw InvalidInput(path + ": cannot write meshes as '" + (ext.empty() ? std::string("(no extension)") : "." + ext) +
                       "' (supported: .off, .obj, .ply)");
  validate_mesh(mesh, path);
  const std::string data = ext == "off"   ? detail::format_off(mesh)
                           : ext == "obj" ? detail::format_obj(mesh)
                                          : detail::format_ply(mesh, options.binary);
  write_atomically(path, data);
}

}  // namespace zoo
