// The posing issue's targets: rotating the head of the ~55k-vertex bear live (rotation handle + the usual
// handles: pose + skin per drag event, target <= 1.5 ms CPU; BM_RigPose in bench_pose.cpp is the position-only
// peer of the same run), and the graph editor's evaluation of 30 tracks x 4 channels x 50 keys per repaint
// (sample_channel + channel_keys for every channel; target <= 5 ms per repaint including the drawing).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "bench_meshes.h"
#include "bench_rigs.h"
#include "zoo/animation_curve.h"
#include "zoo/rig.h"

namespace {

void BM_RotateHead(benchmark::State& state) {
  const zoo::Mesh& m = state.range(0) ? zoo::bench::bear_50k() : zoo::bench::zoo_mesh("bear");
  const zoo::Skeleton sk = zoo::bench::bear_skeleton();
  zoo::Rig rig = zoo::Rig::assemble(m, sk, zoo::build_pseudo_mesh(sk), zoo::bench::bear_weights(m));
  // The rotate tool: the head joint is a control point where it is and a rotation handle; feet, hands and the
  // pelvis hold.
  std::vector<int> handles;
  for (const char* name : {"pelvis", "head", "hand.L", "hand.R", "foot.L", "foot.R"})
    handles.push_back(rig.pseudo_mesh().joint_vertex[static_cast<size_t>(sk.find(name))]);
  rig.set_handles(handles);
  rig.set_rotation_handles({sk.find("head")});
  const zoo::Points targets = rig.handle_positions();
  std::vector<Eigen::Quaterniond> q(1);
  double arap = 0, fit = 0, skin = 0;
  int event = 0;
  for (auto _ : state) {
    const double a = 0.6 * std::sin(0.05 * event++);  // the gizmo dragged back and forth about the up axis
    q[0] = Eigen::Quaterniond(Eigen::AngleAxisd(a, zoo::Vec3(0, 1, 0)));
    const zoo::PoseStats s = rig.pose(targets, q);
    arap += s.arap_ms, fit += s.fit_ms, skin += s.skin_ms;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["arap_ms"] = arap / n;
  state.counters["fit_ms"] = fit / n;
  state.counters["skin_ms"] = skin / n;
  state.counters["vertices"] = static_cast<double>(m.V.rows());
}
BENCHMARK(BM_RotateHead)
    ->ArgNames({"bear_50k"})
    ->Args({0})
    ->Args({1})
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

/// 30 tracks, each with 50 position keys (mixed interpolations and handle types) and 50 rotation keys.
std::vector<zoo::AnimationTrack> graph_tracks() {
  std::vector<zoo::AnimationTrack> tracks(30);
  const zoo::HandleType types[] = {zoo::HandleType::Auto, zoo::HandleType::AutoClamped, zoo::HandleType::Vector,
                                   zoo::HandleType::Aligned, zoo::HandleType::Free};
  for (size_t t = 0; t < tracks.size(); ++t) {
    zoo::AnimationTrack& tr = tracks[t];
    tr.joint = "j" + std::to_string(t);
    tr.extrapolation = t % 3 == 0 ? zoo::Extrapolation::Cyclic : zoo::Extrapolation::Constant;
    for (int k = 0; k < 50; ++k) {
      const double f = 10.0 * k, ph = 0.7 * static_cast<double>(t);
      zoo::AnimationKey key{f, zoo::Vec3(std::sin(0.3 * k + ph), std::cos(0.2 * k + ph), 0.1 * k),
                            k % 7 == 3 ? zoo::Interpolation::Linear : zoo::Interpolation::Smooth};
      for (int c = 0; c < 3; ++c) key.handles[static_cast<size_t>(c)].type = types[static_cast<size_t>(k + c) % 5];
      tr.set_key(key);
      for (int c = 0; c < 3; ++c)
        if (k % 5 >= 3) tr.set_handle(static_cast<size_t>(k), c, true, Eigen::Vector2d(2.5, 0.1 * std::sin(k + c)));
      tr.set_rotation_key(
          {f,
           Eigen::Quaterniond(Eigen::AngleAxisd(0.4 * std::sin(0.25 * k + ph), zoo::Vec3(0, 1, 0.2 * k).normalized())),
           zoo::Interpolation::Smooth});
    }
  }
  return tracks;
}

void BM_GraphEditorRepaint(benchmark::State& state) {
  const std::vector<zoo::AnimationTrack> tracks = graph_tracks();
  const int steps = static_cast<int>(state.range(0));  // samples across the view (about its width in pixels)
  size_t points = 0;
  for (auto _ : state) {
    points = 0;
    for (const zoo::AnimationTrack& t : tracks)
      for (zoo::AnimationChannel c : {zoo::AnimationChannel::X, zoo::AnimationChannel::Y, zoo::AnimationChannel::Z,
                                      zoo::AnimationChannel::Rotation}) {
        const auto s = zoo::sample_channel(t, c, -20, 520, steps);
        const auto k = zoo::channel_keys(t, c);
        points += s.size() + k.size();
      }
    benchmark::DoNotOptimize(points);
  }
  state.counters["points"] = static_cast<double>(points);
}
BENCHMARK(BM_GraphEditorRepaint)
    ->ArgNames({"steps"})
    ->Arg(400)
    ->Arg(1600)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace
