#pragma once
// Reading and writing triangle meshes.
//
// Formats, chosen by the file extension (case-insensitive):
//
//   | extension | read by                                        | written |
//   |-----------|------------------------------------------------|---------|
//   | .off      | our strict line-based parser                   | ascii   |
//   | .obj      | our parser (v / f lines; vt, vn, g, o, ... skipped) | ascii |
//   | .ply      | our parser: ascii, binary_little_endian, binary_big_endian | ascii, or binary little-endian |
//   | .stl      | our parser (ascii and binary)                  | no      |
//   | anything Assimp reads (.fbx .gltf .glb .dae .3ds .blend ...), except .x | Assimp | no |
//
// Why our own parsers: OpenMesh 9's readers hand positions over as float32 (so a double written with full
// precision would not read back exactly), report no line numbers, its OBJ reader silently drops faces and its
// ascii STL reader turns a coordinate it cannot parse ("nan", "abc", "1e999") into an uninitialised value; OFF
// is the format of every zoo mesh and of the original prototype's files, so its errors must say which line is
// wrong. Faces are never put into a halfedge mesh, whose add_face silently drops non-manifold ("complex edge")
// faces that ZooWorld must keep (the original's pseudo mesh has 103 non-manifold edges).
// One file per format: core/src/mesh_io_{off,obj,ply,stl,assimp,write}.cpp.
//
// What every reader does to the file's faces:
//   - Polygons with more than 3 vertices are fan-triangulated from their first vertex: (0,1,2), (0,2,3), ...
//     That is exact for convex polygons (what real meshes contain); a non-convex polygon may get a flipped
//     or overlapping triangle. Counted in MeshReadReport::triangulated_polygons.
//   - A face that uses one vertex twice (degenerate) is dropped whole and counted in dropped_faces.
//     Zero-area faces with three distinct vertices are kept (mesh_stats.h counts them).
//   - Non-manifold faces, isolated vertices and the file's vertex order are kept: vertex i of an OFF/OBJ/PLY
//     file is row i of Mesh::V (constraint files and exports rely on that).
//   - STL is a triangle soup: identical positions are joined into one vertex (counted in joined_vertices).
//   - Assimp formats: every mesh of the scene is transformed to WORLD space by the product of the node
//     transforms from the root down to the node that instances it (a mesh instanced by two nodes appears
//     twice), and all are merged into one mesh. Assimp triangulates and joins identical vertices per mesh
//     (aiProcess_Triangulate | aiProcess_JoinIdenticalVertices); points and lines are dropped (counted in
//     ignored_primitives). Vertices that Assimp keeps apart only because their normals or texture
//     coordinates differ (UV seams, hard edges) are then joined by exact world position, counted in
//     joined_vertices, so that ARAP sees one connected surface instead of pieces cut along every seam.
//
// Errors (zoo/error.h); every message names the file:
//   - IoError:      the file is missing, unreadable, a folder or not a regular file (a device such as
//                   /dev/zero, a pipe); a write failed (e.g. the directory does not exist).
//   - InvalidInput: the extension is not a supported format (for writing: not .off/.obj/.ply);
//                   write_mesh of a mesh that fails validate_mesh.
//   - ParseError:   empty, garbage or truncated content, wrong counts, a non-number, a non-finite
//                   coordinate (names the vertex), a face index out of range (names the face), a file
//                   with no vertices or no faces left. "FILE:LINE: ..." where the line is knowable
//                   (OFF, OBJ, ascii PLY, ascii STL: also a truncated file, a coordinate that is not a
//                   finite number); binary formats name the element instead. A UTF-8 byte-order mark at the
//                   start of a text file is skipped. File content quoted in a message is cut at 40 characters.
// After parsing, the result also goes through validate_mesh (mesh.h) as a last safety net.
#include <string>

#include "zoo/mesh.h"

namespace zoo {

/// What a reader did to the file's content to produce a plain triangle mesh.
struct MeshReadReport {
  std::string format;  ///< "OFF", "OBJ", "PLY (ascii)", "PLY (binary little endian)", "STL", "Assimp: glTF2 ...", ...
  int dropped_faces = 0;          ///< faces that used one vertex twice, dropped whole
  int triangulated_polygons = 0;  ///< faces with more than 3 vertices, fan-triangulated
  int joined_vertices = 0;        ///< vertices merged into an identical one (STL soups, Assimp seams)
  int ignored_primitives = 0;     ///< points and lines in the file (OBJ `l`/`p`, Assimp point/line meshes), skipped
  int source_meshes = 1;          ///< meshes merged (Assimp scenes: instanced meshes; 1 for the other formats)
};

/// Reads a triangle mesh; the format is chosen by the extension (see the table above).
/// @param[in]  path    file to read
/// @param[out] report  if not null, filled with what was dropped / triangulated / joined
/// @return mesh with V #V by 3 and F #F by 3 (counter-clockwise as in the file), valid per validate_mesh
/// @throws IoError, InvalidInput, ParseError (see above)
Mesh read_mesh(const std::string& path, MeshReadReport* report = nullptr);

struct MeshWriteOptions {
  /// PLY only: binary_little_endian (doubles, int32 indices) instead of ascii. Ignored for OFF/OBJ.
  bool binary = false;
};

/// Writes a mesh as .off, .obj or .ply (by extension). Coordinates are written in the shortest decimal form
/// that reads back to the identical double (std::to_chars), so write → read_mesh round trips are exact.
/// The write is ATOMIC: the data goes to a temporary file beside `path`, which is renamed onto `path` only
/// once completely written and closed, so a failed write never leaves a corrupt or half-written `path` and
/// an existing file there stays intact.
/// @param[in] path     target file (.off, .obj or .ply)
/// @param[in] mesh     V #V by 3, F #F by 3; must pass validate_mesh (no NaN ever reaches a file)
/// @param[in] options  see MeshWriteOptions
/// @throws InvalidInput (unsupported extension, invalid mesh), IoError (cannot create/write/rename)
void write_mesh(const std::string& path, const Mesh& mesh, const MeshWriteOptions& options = {});

/// Lower-case extension without the dot ("off" for "a/B.OFF"); empty if none.
std::string mesh_file_extension(const std::string& path);

/// True if read_mesh accepts files with this extension (without the dot, any case).
bool can_read_mesh_extension(const std::string& extension);

}  // namespace zoo
