// zooworld-cli info MESH [--json]: what a mesh file holds and how healthy it is for ARAP.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "command.h"
#include "zoo/mesh_io.h"
#include "zoo/mesh_stats.h"

namespace zoo::cli {
namespace {

const char* kUsage = "zooworld-cli info MESH [--json]";

int run_info(const std::vector<std::string>& argv) {
  Args args(argv, {"json"});
  args.allow_only({"json"});
  args.expect_positionals(1, kUsage);
  const std::string path = args.positional()[0];
  MeshReadReport rep;
  const Mesh mesh = read_mesh(path, &rep);
  const MeshStats s = compute_mesh_stats(mesh);

  if (args.has("json")) {
    nlohmann::ordered_json j;
    j["file"] = path;
    j["format"] = rep.format;
    j["vertices"] = s.vertices;
    j["faces"] = s.faces;
    j["bbox_min"] = {s.bbox_min.x(), s.bbox_min.y(), s.bbox_min.z()};
    j["bbox_max"] = {s.bbox_max.x(), s.bbox_max.y(), s.bbox_max.z()};
    j["bbox_diagonal"] = s.bbox_diagonal;
    j["edges"] = s.edges;
    j["boundary_edges"] = s.boundary_edges;
    j["boundary_loops"] = s.boundary_loops;
    j["non_manifold_edges"] = s.non_manifold_edges;
    j["non_manifold_vertices"] = s.non_manifold_vertices;
    j["orientation_conflicts"] = s.orientation_conflicts;
    j["connected_components"] = s.connected_components;
    j["euler_characteristic"] = s.euler_characteristic;
    j["genus"] = s.genus;
    j["isolated_vertices"] = s.isolated_vertices;
    j["degenerate_faces"] = s.degenerate_faces;
    j["negative_cotangent_share"] = s.negative_cotangent_share;
    j["read"] = {{"dropped_faces", rep.dropped_faces},
                 {"triangulated_polygons", rep.triangulated_polygons},
                 {"joined_vertices", rep.joined_vertices},
                 {"ignored_primitives", rep.ignored_primitives},
                 {"source_meshes", rep.source_meshes}};
    std::cout << j.dump() << "\n";
    return 0;
  }

  auto row = [](const char* name, const std::string& value) { std::printf("%-24s %s\n", name, value.c_str()); };
  auto num = [](long long v) { return std::to_string(v); };
  char buf[256];
  row("file", path);
  row("format", rep.format);
  row("vertices", num(s.vertices));
  row("faces", num(s.faces));
  std::snprintf(buf, sizeof buf, "[%.6g, %.6g, %.6g] .. [%.6g, %.6g, %.6g]", s.bbox_min.x(), s.bbox_min.y(),
                s.bbox_min.z(), s.bbox_max.x(), s.bbox_max.y(), s.bbox_max.z());
  row("bounding box", buf);
  std::snprintf(buf, sizeof buf, "%.6g", s.bbox_diagonal);
  row("bbox diagonal", buf);
  row("edges", num(s.edges));
  row("boundary edges", num(s.boundary_edges) + " (" + num(s.boundary_loops) + " loop(s))");
  row("non-manifold edges", num(s.non_manifold_edges));
  row("non-manifold vertices", num(s.non_manifold_vertices));
  row("orientation conflicts", num(s.orientation_conflicts));
  row("connected components", num(s.connected_components));
  row("euler characteristic", num(s.euler_characteristic));
  row("genus", s.genus >= 0 ? num(s.genus) : std::string("n/a (non-manifold)"));
  row("isolated vertices", num(s.isolated_vertices));
  row("degenerate faces", num(s.degenerate_faces));
  std::snprintf(buf, sizeof buf, "%.2f%% of edges", 100.0 * s.negative_cotangent_share);
  row("negative cotangent", buf);
  if (rep.dropped_faces || rep.triangulated_polygons || rep.joined_vertices || rep.ignored_primitives) {
    std::snprintf(buf, sizeof buf,
                  "%d degenerate face(s) dropped, %d polygon(s) triangulated, %d vertex(es) joined, "
                  "%d point/line primitive(s) ignored",
                  rep.dropped_faces, rep.triangulated_polygons, rep.joined_vertices, rep.ignored_primitives);
    row("while reading", buf);
  }
  return 0;
}

ZOO_COMMAND("info", "print vertex/face counts, bounding box and topology/quality statistics of a mesh",
            "usage: " + std::string(kUsage) +
                "\n\n"
                "Reads MESH (.off .obj .ply .stl, or anything Assimp reads: .fbx .gltf .glb .dae ...; all meshes\n"
                "of a scene merged in world space) and prints:\n"
                "  vertices, faces, bounding box and its diagonal, edges, boundary edges and loops,\n"
                "  non-manifold edges (in more than 2 faces) and vertices, orientation conflicts,\n"
                "  connected components, Euler characteristic V - E + F, genus (manifold meshes),\n"
                "  isolated vertices, zero-area faces, and the share of edges with a negative\n"
                "  cotangent weight (the edges that hurt a raw-weight ARAP solve).\n"
                "\noptions:\n"
                "  --json   print one JSON object instead of the table\n"
                "  --help   this text\n"
                "\nExit status: 0 on success, 1 if the file is missing or malformed (message on stderr).\n",
            run_info);

}  // namespace
}  // namespace zoo::cli
