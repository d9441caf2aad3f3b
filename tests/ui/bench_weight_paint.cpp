// zoo_ui_bench, weight paint: what one brush dab costs the editor on the 55k bear (examples/zoo/bear_walk.zoo,
// posed at frame 6 of its walk, so every dab moves the surface): Document::weight_dab (the core's dab, the
// rig's re-skin of the changed vertices, the document's posed copy of them) plus the viewport's per-frame
// work after it: the heat map's per-vertex weights (SceneQueries::bone_weights) and the surface's float
// positions + normals (SurfaceBuffers::update, before glBufferSubData). The peer is the document part alone.
// Core target (issue 14): a dab (find + update + re-skin) ≤ 4 ms CPU, zoo_bench's BM_BrushDab_*.
#include <benchmark/benchmark.h>

#include <QString>
#include <algorithm>
#include <cmath>

#include "zoo/project.h"
#include "zoo/rig.h"
#include "zoo/ui/document.h"
#include "zoo/ui/rig_controller.h"
#include "zoo/ui/scene_queries.h"
#include "zoo/ui/surface_buffers.h"

namespace {

struct PaintScene {
  zoo::ui::Document doc;
  zoo::Vec3 a, b;
  double radius = 0;
  bool ok = false;
  std::string error;
  PaintScene() {
    try {
      doc.open_project_file(QString::fromUtf8(ZOO_SOURCE_DIR "/examples/zoo/bear_walk.zoo"));
      doc.rig_controller().install(std::make_shared<zoo::Rig>(zoo::rig_from_project(doc.rig_project())));
      doc.set_current_frame(doc.clip().first_frame + 6);
      // A thigh: the first joint named like one, else the first bone's end.
      int j = -1;
      for (int k = 0; k < doc.joint_count() && j < 0; ++k)
        if (doc.skeleton().joint(k).name.find("thigh") != std::string::npos ||
            doc.skeleton().joint(k).name.find("knee") != std::string::npos)
          j = k;
      if (j < 0) j = doc.skeleton().bone(0).child_joint;
      doc.set_selected_joint(j);
      // Two surface points near the bone: the rest vertices nearest its two ends.
      const zoo::Mesh& m = doc.mesh();
      const int bone = doc.heat_bone();
      auto nearest = [&](const zoo::Vec3& p) {
        Eigen::Index i = 0;
        (m.V.rowwise() - p.transpose()).rowwise().squaredNorm().minCoeff(&i);
        return zoo::Vec3(m.V.row(i).transpose());
      };
      const zoo::Skeleton& sk = doc.skeleton();
      a = nearest(sk.joint(sk.bone(bone).parent_joint).position);
      b = nearest(sk.joint(sk.bone(bone).child_joint).position);
      radius = 0.05 * (m.V.colwise().maxCoeff() - m.V.colwise().minCoeff()).norm();
      ok = doc.begin_weight_stroke();
      if (!ok) error = "no stroke";
    } catch (const std::exception& e) {
      error = e.what();  // the zoo meshes are not in this checkout
    }
  }
};

void run(benchmark::State& state, bool view_work) {
  const double scale = static_cast<double>(state.range(0)) / 5.0;  // radius: range(0) % of the diagonal
  static PaintScene s;
  if (!s.ok) {
    state.SkipWithError(s.error.c_str());
    return;
  }
  zoo::ui::WeightPaintSettings p = s.doc.weight_paint_settings();
  p.mode = zoo::BrushMode::Add;
  p.strength = 0.05;  // small steps: every dab changes weights for many iterations
  p.mirror = true;
  s.doc.set_weight_paint_settings(p);
  zoo::ui::SceneQueries scene(&s.doc);
  zoo::ui::SurfaceBuffers buffers;
  buffers.set_topology(s.doc.mesh().F, s.doc.mesh().vertex_count());
  size_t changed = 0;
  int k = 0;
  for (auto _ : state) {
    const double t = 0.5 + 0.5 * std::sin(0.1 * k);
    p.mode = (k++ / 8) % 2 ? zoo::BrushMode::Subtract : zoo::BrushMode::Add;  // never saturates
    s.doc.set_weight_paint_settings(p);
    const std::vector<int> c = s.doc.weight_dab(s.a + t * (s.b - s.a), s.radius * scale);
    changed += c.size();
    if (view_work) {
      benchmark::DoNotOptimize(scene.bone_weights(s.doc.heat_bone()).data());
      buffers.update(s.doc.posed_vertices());
      benchmark::DoNotOptimize(buffers.normals().data());
    }
  }
  state.counters["vertices"] = s.doc.mesh().vertex_count();
  state.counters["changed/dab"] =
      static_cast<double>(changed) / std::max<double>(1, static_cast<double>(state.iterations()));
}

void BM_WeightDabEditor_Bear_Document(benchmark::State& state) { run(state, false); }
BENCHMARK(BM_WeightDabEditor_Bear_Document)->Arg(5)->Arg(10)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

void BM_WeightDabEditor_Bear_WithViewFrame(benchmark::State& state) { run(state, true); }
BENCHMARK(BM_WeightDabEditor_Bear_WithViewFrame)
    ->Arg(5)
    ->Arg(10)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();

}  // namespace
