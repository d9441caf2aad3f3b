// zoo_graph_editor_bench: what a repaint of the graph editor costs (CPU, QPainter into an image; Google
// Benchmark, not part of the test run). Issue 12's target: 30 tracks × 4 channels × 50 keys stay responsive,
// ≤ 5 ms per repaint. Cases (the view 1600 × 600, every curve shown, four curves with selected keys, so
// their handles are drawn):
//  - BM_GraphRepaint_Pan: the view moved, so every curve's path is rebuilt (cubics between keys, the
//    extrapolation and the rotation curves sampled through the core) and drawn: pan / zoom / resize.
//  - BM_GraphRepaint_Cached: the same view again (the playhead moved, a hover): the paths are reused.
//  - BM_GraphRepaint_Edit: a key drag's step (one key of one track moved): the clip changes
//    (Document::change_clip, merged), the curves' keys and handles are recomputed (zoo::channel_keys), the
//    changed rotation curve resampled, and everything is drawn.
//  - BM_GraphRepaint_NewClip: every track changed (an undo of a generated gait): all curves recomputed.
//  - BM_DopeSheetRepaint: the peer, the dope sheet (TimelineView) painting the same clip.
// Run: build-*/tests/ui/zoo_graph_editor_bench (offscreen; no display needed).
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QImage>
#include <cmath>
#include <string>

#include "zoo/primitives.h"
#include "zoo/ui/document.h"
#include "zoo/ui/graph_editor.h"
#include "zoo/ui/timeline.h"

namespace {

using zoo::AnimationChannel;

constexpr int kTracks = 30, kKeys = 50;

/// 30 tracks, each with 50 position keys (x, y, z) and 50 rotation keys; handle types and interpolations mixed.
zoo::AnimationClip big_clip(double phase = 0) {
  zoo::AnimationClip c;
  c.first_frame = 0;
  c.last_frame = 2 * (kKeys - 1);
  for (int t = 0; t < kTracks; ++t) {
    zoo::AnimationTrack tr;
    tr.joint = "joint" + std::to_string(t);
    tr.extrapolation = static_cast<zoo::Extrapolation>(t % 3);
    for (int k = 0; k < kKeys; ++k) {
      const double f = 2.0 * k, a = 0.3 * k + 0.7 * t + phase;
      zoo::AnimationKey key{f, zoo::Vec3(std::sin(a), std::cos(1.3 * a), 0.5 * std::sin(0.7 * a + 1))};
      key.interpolation = k % 7 == 3    ? zoo::Interpolation::Linear
                          : k % 11 == 5 ? zoo::Interpolation::Constant
                                        : zoo::Interpolation::Smooth;
      for (auto& h : key.handles) h.type = static_cast<zoo::HandleType>((k + t) % 3);  // auto, clamped, vector
      tr.set_key(key);
      tr.set_rotation_key({f, Eigen::Quaterniond(Eigen::AngleAxisd(1.2 * std::sin(a), zoo::Vec3(0, 0, 1)))});
    }
    c.tracks.push_back(std::move(tr));
  }
  return c;
}

struct Scene {
  zoo::ui::Document doc;
  zoo::ui::GraphView view{&doc};
  QImage image{1600, 600, QImage::Format_ARGB32_Premultiplied};
  Scene() {
    doc.reset_to_mesh(zoo::make_cylinder(0.3, 3.0, 8, 8), QString(), zoo::UpAxis::Z);
    doc.change_clip(big_clip(), QStringLiteral("bench"));
    view.resize(image.size());
    view.frame_all();
    zoo::ui::GraphKeySelection sel;  // four curves with a selected key: their handles are drawn
    for (int t = 0; t < 4; ++t) sel.insert({t, static_cast<AnimationChannel>(t % 3), 2.0 * (10 + t)});
    view.set_selection(sel);
  }
  void paint() {
    view.render(&image);
    benchmark::DoNotOptimize(image.constBits());
  }
  int keys_drawn() const { return kTracks * 4 * kKeys; }
};

void BM_GraphRepaint_Pan(benchmark::State& state) {
  Scene s;
  const auto r = s.view.view_range();
  double d = 0;
  for (auto _ : state) {
    d = d > 1 ? 0 : d + 0.01;
    s.view.set_view_range({r.f0 + d, r.f1 + d, r.v0, r.v1});
    s.paint();
  }
  state.counters["keys"] = s.keys_drawn();
  double pts = 0;
  for (int t = 0; t < kTracks; ++t)
    for (auto c : {AnimationChannel::X, AnimationChannel::Y, AnimationChannel::Z, AnimationChannel::Rotation})
      pts += static_cast<double>(s.view.drawn_curve(t, c).size());
  state.counters["points"] = pts;
}
BENCHMARK(BM_GraphRepaint_Pan)->Unit(benchmark::kMillisecond)->Repetitions(5)->DisplayAggregatesOnly(true);

void BM_GraphRepaint_Cached(benchmark::State& state) {
  Scene s;
  for (auto _ : state) s.paint();
  state.counters["keys"] = s.keys_drawn();
}
BENCHMARK(BM_GraphRepaint_Cached)->Unit(benchmark::kMillisecond)->Repetitions(5)->DisplayAggregatesOnly(true);

void BM_GraphRepaint_Edit(benchmark::State& state) {
  Scene s;
  const zoo::AnimationClip a = s.doc.clip();
  zoo::AnimationClip b = a;  // one key of one track moved (in value and by its rotation): a drag's step
  b.tracks[0].keys[20].position.x() += 0.1;
  b.tracks[0].rotation_keys[20].rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, zoo::Vec3(0, 0, 1)));
  const int merge = s.doc.begin_key_drag();
  bool flip = false;
  for (auto _ : state) {
    flip = !flip;
    s.doc.change_clip(flip ? b : a, QStringLiteral("bench edit"), merge);
    s.paint();
  }
  s.doc.end_key_drag();
  state.counters["keys"] = s.keys_drawn();
}
BENCHMARK(BM_GraphRepaint_Edit)->Unit(benchmark::kMillisecond)->Repetitions(5)->DisplayAggregatesOnly(true);

void BM_GraphRepaint_NewClip(benchmark::State& state) {
  Scene s;
  const zoo::AnimationClip a = s.doc.clip(), b = big_clip(0.01);
  bool flip = false;
  for (auto _ : state) {
    flip = !flip;
    s.doc.change_clip(flip ? b : a, QStringLiteral("bench clip"), 1);
    s.paint();
  }
  state.counters["keys"] = s.keys_drawn();
}
BENCHMARK(BM_GraphRepaint_NewClip)->Unit(benchmark::kMillisecond)->Repetitions(5)->DisplayAggregatesOnly(true);

void BM_DopeSheetRepaint(benchmark::State& state) {
  zoo::ui::Document doc;
  doc.reset_to_mesh(zoo::make_cylinder(0.3, 3.0, 8, 8), QString(), zoo::UpAxis::Z);
  doc.change_clip(big_clip(), QStringLiteral("bench"));
  zoo::ui::TimelineView view(&doc);
  QImage image(1600, 600, QImage::Format_ARGB32_Premultiplied);
  view.resize(image.size());
  for (auto _ : state) {
    view.render(&image);
    benchmark::DoNotOptimize(image.constBits());
  }
}
BENCHMARK(BM_DopeSheetRepaint)->Unit(benchmark::kMillisecond)->Repetitions(5)->DisplayAggregatesOnly(true);

}  // namespace

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);  // widgets painting into an image
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
