// The curve skeleton (curve_skeleton.h): the only translation unit that includes CGAL.
#ifndef CGAL_EIGEN3_ENABLED
#define CGAL_EIGEN3_ENABLED
#endif
// The meso skeleton's items come from an arena so that the flow's remeshing (which orders edges by address)
// is repeatable (flow_arena.h).
#include "flow_arena.h"
#define CGAL_ALLOCATOR(T) zoo::detail::ArenaAllocator<T>
#include "zoo/curve_skeleton.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mean_curvature_flow_skeletonization.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Edge_length_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Midpoint_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "principal_frame.h"
#include "zoo/error.h"

namespace zoo {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
using Skeletonization = CGAL::Mean_curvature_flow_skeletonization<SurfaceMesh>;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace SMS = CGAL::Surface_mesh_simplification;

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Fills the hole bounded by h with a fan around the loop's centroid (for loops too long for CGAL's
// dynamic-programming hole triangulation, which is cubic in the loop length).
void fan_fill(SurfaceMesh& sm, SurfaceMesh::Halfedge_index h) {
  std::vector<SurfaceMesh::Vertex_index> loop;
  double c[3] = {0, 0, 0};
  for (auto hh : CGAL::halfedges_around_face(h, sm)) {
    const auto v = sm.target(hh);
    loop.push_back(v);
    const Point& p = sm.point(v);
    c[0] += p.x(), c[1] += p.y(), c[2] += p.z();
  }
  const double n = static_cast<double>(loop.size());
  const auto centre = sm.add_vertex(Point(c[0] / n, c[1] / n, c[2] / n));
  // The border halfedges run opposite to the faces that would close the hole: a face (centre, b, a) for each
  // border halfedge a -> b keeps the orientation consistent.
  for (size_t i = 0; i < loop.size(); ++i) {
    const auto a = loop[i], b = loop[(i + 1) % loop.size()];
    sm.add_face(a, b, centre);
  }
}

// The arena for the flow on a mesh of `vertices` vertices: the meso skeleton's items and everything its
// remeshing creates over the iterations (measured: 1.8 KiB per vertex over a whole flow on the triceratops),
// with a wide margin; only the pages used are ever touched.
std::size_t arena_bytes(std::size_t vertices) { return std::max<std::size_t>(32u << 20, vertices * (16u << 10)); }

}  // namespace

std::vector<std::vector<int>> CurveSkeleton::adjacency() const {
  std::vector<std::vector<int>> adj(static_cast<size_t>(node_count()));
  for (const auto& e : edges) {
    adj[static_cast<size_t>(e[0])].push_back(e[1]);
    adj[static_cast<size_t>(e[1])].push_back(e[0]);
  }
  return adj;
}

CurveSkeleton compute_curve_skeleton(const Mesh& mesh, const CurveSkeletonOptions& options,
                                     const ProgressCallback& progress, CurveSkeletonStats* stats_out) {
  validate_mesh(mesh, "curve skeleton input");
  if (options.target_vertices < 100)
    throw InvalidInput("curve skeleton: target_vertices must be >= 100, got " +
                       std::to_string(options.target_vertices));
  if (options.max_iterations < 1)
    throw InvalidInput("curve skeleton: max_iterations must be >= 1, got " + std::to_string(options.max_iterations));
  CurveSkeletonStats stats;
  stats.input_vertices = mesh.vertex_count();
  report_progress(progress, 0.0, "repairing the mesh");

  // 1. Polygon soup repair and orientation.
  auto t = std::chrono::steady_clock::now();
  // The flow in the mesh's own frame (centroid, principal axes signed by the shape; principal_frame.h): it
  // is not numerically invariant (the same shape with its coordinates permuted rounds its sums differently,
  // and the simplification's and remeshing's ties break differently: single joints moved by up to 11% of
  // the diagonal under a 90° turn). In this frame a rotated copy has the same coordinates up to rounding,
  // and after quantisation almost always bit for bit.
  const Vec3 centre = mesh.V.colwise().mean().transpose();
  const Eigen::Matrix3d axes = detail::principal_axes(mesh.V, centre);
  Points local = (mesh.V.rowwise() - centre.transpose()) * axes;
  detail::quantize(local, 30);
  std::vector<Point> points;
  points.reserve(static_cast<size_t>(mesh.vertex_count()));
  for (int i = 0; i < mesh.vertex_count(); ++i) {
    points.emplace_back(local(i, 0), local(i, 1), local(i, 2));
  }
  local.resize(0, 3);
  std::vector<std::vector<std::size_t>> polygons(static_cast<size_t>(mesh.face_count()));
  for (int f = 0; f < mesh.face_count(); ++f)
    polygons[static_cast<size_t>(f)] = {static_cast<std::size_t>(mesh.F(f, 0)), static_cast<std::size_t>(mesh.F(f, 1)),
                                        static_cast<std::size_t>(mesh.F(f, 2))};
  PMP::repair_polygon_soup(points, polygons);
  PMP::orient_polygon_soup(points, polygons);
  SurfaceMesh sm;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
  points.clear();
  polygons.clear();
  if (sm.number_of_faces() < 4) throw InvalidInput("curve skeleton: fewer than 4 usable triangles after repair");
  stats.components_dropped = static_cast<int>(PMP::keep_largest_connected_components(sm, 1));
  sm.collect_garbage();
  stats.repair_ms = ms_since(t);
  report_progress(progress, 0.05, "closing holes");

  // 2. Close every boundary loop.
  t = std::chrono::steady_clock::now();
  std::vector<SurfaceMesh::Halfedge_index> cycles;
  PMP::extract_boundary_cycles(sm, std::back_inserter(cycles));
  for (auto h : cycles) {
    int length = 0;
    for (auto hh : CGAL::halfedges_around_face(h, sm)) {
      (void)hh;
      ++length;
    }
    if (length <= 300) {
      std::vector<SurfaceMesh::Face_index> patch;
      PMP::triangulate_hole(sm, h, std::back_inserter(patch));
      if (patch.empty()) fan_fill(sm, h);
    } else {
      fan_fill(sm, h);
    }
    ++stats.holes_filled;
  }
  if (!CGAL::is_closed(sm) || !CGAL::is_triangle_mesh(sm))
    throw InvalidInput("curve skeleton: the mesh could not be closed (non-manifold boundary left after filling " +
                       std::to_string(stats.holes_filled) + " holes)");
  // Outward: the flow's medial attraction takes each vertex's Voronoi pole on the side opposite to its normal,
  // so an inward-facing surface (a mirrored copy of a file, or a file written inside out) would be pulled
  // towards poles outside the body. orient_polygon_soup only makes the orientation consistent.
  if (!PMP::is_outward_oriented(sm)) {
    PMP::reverse_face_orientations(sm);
    stats.reoriented = true;
  }
  stats.close_ms = ms_since(t);
  report_progress(progress, 0.1, "simplifying");

  // 3. Simplify (a closed mesh has E = 3V - 6 + 6g edges; aim at the vertex count).
  t = std::chrono::steady_clock::now();
  if (static_cast<int>(sm.number_of_vertices()) > options.target_vertices) {
    SMS::Count_stop_predicate<SurfaceMesh> stop(static_cast<std::size_t>(3 * options.target_vertices));
    // Shortest edge first, collapsed to its midpoint: several times faster than Lindstrom-Turk, and the
    // flow only needs the shape, not a faithful low-poly surface.
    SMS::edge_collapse(sm, stop,
                       CGAL::parameters::get_cost(SMS::Edge_length_cost<SurfaceMesh>())
                           .get_placement(SMS::Midpoint_placement<SurfaceMesh>()));
    sm.collect_garbage();
  }
  // A coarse mesh (a few hundred vertices) gives the flow too few vertices to resolve the limbs: Loop
  // subdivision until it has at least half the target.
  for (int round = 0; round < 4 && static_cast<int>(sm.number_of_vertices()) < options.target_vertices / 2; ++round)
    CGAL::Subdivision_method_3::Loop_subdivision(sm, CGAL::parameters::number_of_iterations(1));
  stats.simplified_vertices = static_cast<int>(sm.number_of_vertices());
  stats.simplify_ms = ms_since(t);
  if (sm.number_of_faces() < 4) throw InvalidInput("curve skeleton: the mesh simplified to nothing");
  report_progress(progress, 0.3, "mean curvature flow");

  // 4. The flow, one contraction at a time (CGAL's contract_until_convergence, with progress and cancel).
  t = std::chrono::steady_clock::now();
  // The arena outlives every CGAL object that allocates from it (mcs, graph).
  detail::FlowArena arena(arena_bytes(sm.number_of_vertices()));
  Skeletonization mcs(sm);
  const double original_area = PMP::area(sm);
  double last_area = 0;
  for (int it = 0; it < options.max_iterations; ++it) {
    mcs.contract_geometry();
    mcs.remesh();
    mcs.detect_degeneracies();
    stats.iterations = it + 1;
    const double area = PMP::area(mcs.meso_skeleton());
    const double change = std::abs(last_area - area) / original_area;
    if (change < mcs.area_variation_factor()) break;
    last_area = area;
    // The area falls roughly geometrically; the share of it gone is a fair progress measure.
    const double done = std::clamp(1.0 - area / original_area, 0.0, 1.0);
    report_progress(progress, 0.3 + 0.6 * done, "mean curvature flow, iteration " + std::to_string(it + 1));
  }
  stats.flow_ms = ms_since(t);
  report_progress(progress, 0.9, "converting to a curve");

  t = std::chrono::steady_clock::now();
  Skeletonization::Skeleton graph;
  mcs.convert_to_skeleton(graph);
  CurveSkeleton out;
  const auto n = boost::num_vertices(graph);
  if (n == 0) throw InvalidInput("curve skeleton: the flow produced no skeleton");
  out.nodes.resize(static_cast<Eigen::Index>(n), 3);
  out.radius.assign(n, 0.0);
  for (auto v : CGAL::make_range(boost::vertices(graph))) {
    const Point& p = graph[v].point;
    out.nodes.row(static_cast<Eigen::Index>(v)) << p.x(), p.y(), p.z();
    double sum = 0;
    int count = 0;
    for (auto sv : graph[v].vertices) {
      const Point& q = sm.point(sv);
      sum += std::sqrt(CGAL::squared_distance(p, q));
      ++count;
    }
    out.radius[v] = count > 0 ? sum / count : 0.0;
  }
  // Nodes no surface vertex collapsed onto take their neighbours' mean radius.
  for (auto e : CGAL::make_range(boost::edges(graph)))
    out.edges.push_back({static_cast<int>(boost::source(e, graph)), static_cast<int>(boost::target(e, graph))});
  const auto adj = out.adjacency();
  for (size_t i = 0; i < n; ++i)
    if (!(out.radius[i] > 0)) {
      double s = 0;
      int c = 0;
      for (int j : adj[i])
        if (out.radius[static_cast<size_t>(j)] > 0) s += out.radius[static_cast<size_t>(j)], ++c;
      out.radius[i] = c > 0 ? s / c : 1e-3 * bounding_box_diagonal(mesh.V);
    }
  // Back from the mesh's own frame.
  out.nodes = ((out.nodes * axes.transpose()).rowwise() + centre.transpose()).eval();
  stats.convert_ms = ms_since(t);
  if (stats_out) *stats_out = stats;
  report_progress(progress, 1.0, "curve skeleton done");
  return out;
}

}  // namespace zoo
