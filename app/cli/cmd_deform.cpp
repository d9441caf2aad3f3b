// zooworld-cli deform: whole-surface ARAP with vertex constraints.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

#include "command.h"
#include "zoo/arap_solver.h"
#include "zoo/constraints_io.h"
#include "zoo/deformation_metrics.h"
#include "zoo/error.h"
#include "zoo/export_range.h"
#include "zoo/mesh_io.h"

namespace zoo::cli {
namespace {

const char* kUsage = "zooworld-cli deform MESH --constraints FILE -o OUT.(off|obj|ply) [options]";

int run_deform(const std::vector<std::string>& argv) {
  Args args(argv, {"stats", "quality"});
  args.allow_only({"constraints", "output", "iterations", "tolerance", "energy", "weights", "stats", "quality"});
  args.expect_positionals(1, kUsage);
  const auto constraints_path = args.get("constraints");
  const auto out_path = args.get("output");
  if (!constraints_path) throw InvalidInput("missing --constraints FILE; usage: " + std::string(kUsage));
  if (!out_path) throw InvalidInput("missing -o OUT; usage: " + std::string(kUsage));
  const int iterations = args.integer("iterations", 100, 0);
  const double tolerance = args.number("tolerance", 1e-6);
  if (tolerance < 0) throw InvalidInput("option --tolerance: must be >= 0");
  ArapOptions opt;
  const std::string energy = args.get_or("energy", "spokes-and-rims");
  if (energy == "spokes")
    opt.energy = ArapEnergy::Spokes;
  else if (energy == "spokes-and-rims")
    opt.energy = ArapEnergy::SpokesAndRims;
  else
    throw InvalidInput("option --energy: '" + energy + "' is not one of spokes, spokes-and-rims");
  const std::string weights = args.get_or("weights", weight_policy_name(opt.weights));
  opt.weights = parse_weight_policy(weights, "option --weights");

  const Mesh mesh = read_mesh(args.positional()[0]);
  const VertexConstraints c = read_constraints(*constraints_path, mesh.vertex_count());

  // Every written coordinate finite and within float32's range (zoo/export_range.h; the mesh has no unit here): a
  // constraint's target beyond it is refused before the solve, a deformed vertex beyond it after.
  const Eigen::Index k = first_row_beyond_export_range(c.target, 1.0);
  if (k >= 0)
    throw InvalidInput(*constraints_path + ": the target of vertex " + std::to_string(c.index[static_cast<size_t>(k)]) +
                       " " + export_range_fault(c.target, k, 1.0) + "; " + *out_path + " not written");
  ArapSolver arap;
  arap.precompute(mesh.V, mesh.F, c.index, opt);
  Points P = mesh.V;
  const ArapSolveStats s = arap.solve(c.target, P, iterations, tolerance);
  if (const Eigen::Index v = first_row_beyond_export_range(P, 1.0); v >= 0)
    throw InvalidInput(args.positional()[0] + ": deformed vertex " + std::to_string(v) + " " +
                       export_range_fault(P, v, 1.0) + "; " + *out_path + " not written");
  write_mesh(*out_path, Mesh{P, mesh.F});

  if (args.has("stats")) {
    nlohmann::json j;
    j["vertices"] = mesh.vertex_count();
    j["faces"] = mesh.face_count();
    j["constraints"] = c.index.size();
    j["held_vertices"] = arap.held_vertices().size();
    j["energy"] = energy;
    j["weights"] = weights;
    j["precompute_ms"] = arap.precompute_ms();
    j["iterations"] = s.iterations;
    j["converged"] = s.converged;
    j["ms_per_iteration"] = s.ms_per_iteration;
    j["ms_global_per_iteration"] = s.iterations ? s.ms_global / s.iterations : 0.0;  // right-hand side + solve
    j["ms_local_per_iteration"] = s.iterations ? s.ms_local / s.iterations : 0.0;    // rotation fits + energy
    j["solve_ms"] = s.ms_total;
    j["energy_first"] = s.energy.front();
    j["energy_last"] = s.energy.back();
    if (args.has("quality")) {
      const DeformationQuality q = measure_deformation(mesh.V, P, mesh.F);
      j["flipped_triangles"] = q.flipped_triangles;
      j["edge_distortion_mean"] = q.edge_distortion_mean;
      j["edge_distortion_max"] = q.edge_distortion_max;
      j["area_distortion_mean"] = q.area_distortion_mean;
      j["triangle_distortion_mean"] = q.triangle_distortion_mean;
      j["triangle_distortion_max"] = q.triangle_distortion_max;
    }
    std::cout << j.dump() << "\n";
  }
  return 0;
}

ZOO_COMMAND("deform", "whole-surface ARAP deformation with vertex constraints",
            "usage: zooworld-cli deform MESH --constraints FILE -o OUT.(off|obj|ply) [options]\n\n"
            "Deforms MESH as rigidly as possible so that the constrained vertices reach their targets.\n"
            "Output vertex order = input vertex order. Vertices of a connected component without any\n"
            "constraint stay where they are.\n\n"
            "  --constraints FILE   one 'index x y z' line per constrained vertex (its target); '#' comments\n"
            "  -o, --output OUT     result mesh (.off, .obj or .ply)\n"
            "  --iterations N       flip-flop iterations at most (default 100)\n"
            "  --tolerance T        stop when the energy decreases by less than T relatively (default 1e-6;\n"
            "                       0 runs all iterations)\n"
            "  --energy E           spokes | spokes-and-rims (default spokes-and-rims)\n"
            "  --weights W          what becomes of negative cotangent weights (docs/arap.md compares them):\n"
            "                       clamped (the default: raised to a small relative floor), per-angle (each\n"
            "                       cotangent clamped at 0), zero (negative edge weights set to 0, CGAL's\n"
            "                       spokes), intrinsic-delaunay (cotangents of the intrinsic Delaunay\n"
            "                       triangulation), raw (signed, CGAL's spokes-and-rims; may flip triangles\n"
            "                       or be refused)\n"
            "  --stats              print one JSON line: vertices, faces, constraints, precompute_ms,\n"
            "                       ms_per_iteration (and its global/local split), iterations,\n"
            "                       energy_first, energy_last, ...\n"
            "  --quality            with --stats: also flipped_triangles, edge/area distortion and the\n"
            "                       weight-free triangle distortion (docs/arap.md)\n",
            run_deform);

}  // namespace
}  // namespace zoo::cli
