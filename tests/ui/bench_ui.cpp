// zoo_ui_bench: what the editor's live paths cost (Google Benchmark; not part of the test run).
//  - BM_Surface*: the CPU part of the viewport's live surface upload. Per drag frame the viewport converts
//    the posed surface to floats and recomputes smooth normals (SurfaceBuffers::update) before glBufferSubData.
//  - BM_BearWalk*: File ▸ Export… of examples/zoo/bear_walk.zoo: the GUI thread's part (Document::to_project)
//    and the worker's (export_project_animation: rig from the cached weights, bake, write the .glb).
// Run: build-*/tests/ui/zoo_ui_bench
#include <benchmark/benchmark.h>

#include <QCoreApplication>
#include <QDir>
#include <QTemporaryDir>

#include "zoo/export_project.h"
#include "zoo/mesh_io.h"
#include "zoo/project.h"
#include "zoo/ui/document.h"
#include "zoo/primitives.h"
#include "zoo/ui/surface_buffers.h"
#include "zoo/ui/rig_controller.h"
#include "zoo/ui/viewport.h"
#include "zoo/rig.h"

namespace {

void run(benchmark::State& state, const zoo::Mesh& m) {
  zoo::ui::SurfaceBuffers b;
  b.set_topology(m.F, m.vertex_count());
  zoo::Points V = m.V;
  double t = 0;
  for (auto _ : state) {
    V(0, 0) = t;  // a different surface every frame
    t += 1e-6;
    b.update(V);
    benchmark::DoNotOptimize(b.normals().data());
  }
  state.counters["vertices"] = m.vertex_count();
  state.counters["triangles"] = m.face_count();
}

void BM_SurfaceUpdate_Sphere50k(benchmark::State& state) {
  static const zoo::Mesh m = zoo::make_sphere(1.0, 160, 320);  // 50,882 vertices, 101,760 triangles
  run(state, m);
}
BENCHMARK(BM_SurfaceUpdate_Sphere50k)->Unit(benchmark::kMillisecond);

void BM_SurfaceUpdate_Armadillo(benchmark::State& state) {
  static const zoo::Mesh m = [] {
    try {
      return zoo::read_mesh(std::string(ZOO_ZOO_MESH_DIR) + "/armadillo.off");
    } catch (const std::exception&) {
      return zoo::make_sphere(1.0, 110, 236);
    }
  }();
  run(state, m);
}
BENCHMARK(BM_SurfaceUpdate_Armadillo)->Unit(benchmark::kMillisecond);

void BM_SurfaceTopology_Sphere50k(benchmark::State& state) {
  static const zoo::Mesh m = zoo::make_sphere(1.0, 160, 320);
  for (auto _ : state) {
    zoo::ui::SurfaceBuffers b;
    b.set_topology(m.F, m.vertex_count());
    benchmark::DoNotOptimize(b.indices().data());
  }
}
BENCHMARK(BM_SurfaceTopology_Sphere50k)->Unit(benchmark::kMillisecond);

const char* bear_walk() { return ZOO_SOURCE_DIR "/examples/zoo/bear_walk.zoo"; }

void BM_BearWalkToProject(benchmark::State& state) {
  zoo::ui::Document doc;
  try {
    doc.open_project_file(QString::fromUtf8(bear_walk()));
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());  // the zoo meshes are not in this checkout
    return;
  }
  for (auto _ : state) {
    zoo::Project p = doc.to_project();
    benchmark::DoNotOptimize(p.skeleton);
  }
  state.counters["vertices"] = doc.mesh().vertex_count();
}
BENCHMARK(BM_BearWalkToProject)->Unit(benchmark::kMillisecond);

// The onion skin's CPU cost per frame during playback: 4 skeleton ghosts (2 before, 2 after) of the bear walk,
// looked up in the baked clip (baked once per clip change, outside the loop) and turned into line data; the
// GPU buffer is uploaded only when they change. Target (issue): ≤ 2 ms per frame.
void BM_OnionSkinFrame_BearWalk(benchmark::State& state) {
  zoo::ui::Document doc;
  try {
    doc.open_project_file(QString::fromUtf8(bear_walk()));
    doc.rig_controller().install(std::make_shared<zoo::Rig>(zoo::rig_from_project(doc.rig_project())));
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  zoo::ui::DisplaySettings d = doc.display();
  d.onion_skin = true;
  doc.set_display(d);
  benchmark::DoNotOptimize(doc.onion_ghosts().size());  // the bake
  const int first = doc.clip().first_frame, n = doc.clip().last_frame - first + 1;
  int f = 0;
  size_t floats = 0;
  for (auto _ : state) {
    state.PauseTiming();
    doc.set_current_frame(first + (f++ % n), false);  // posing the frame is not the onion skin's cost
    state.ResumeTiming();
    const auto ghosts = doc.onion_ghosts();
    const std::vector<float> lines = zoo::ui::onion_line_data(doc.skeleton(), ghosts);
    floats = lines.size();
    benchmark::DoNotOptimize(lines.data());
  }
  state.counters["joints"] = doc.joint_count();
  state.counters["floats"] = static_cast<double>(floats);
}
BENCHMARK(BM_OnionSkinFrame_BearWalk)->Unit(benchmark::kMillisecond);

void BM_BearWalkExportGlb(benchmark::State& state) {
  zoo::Project project;
  try {
    project = zoo::load_project(bear_walk());
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  QTemporaryDir dir;
  zoo::ExportOptions o;
  o.format = zoo::ExportFormat::Glb;
  o.path = QDir(dir.path()).filePath(QStringLiteral("bear_walk.glb")).toStdString();
  zoo::ExportReport r;
  for (auto _ : state) r = zoo::export_project_animation(project, bear_walk(), o);
  state.counters["frames"] = r.frame_count;
  state.counters["rig_ms"] = r.rig_ms;
  state.counters["bake_ms"] = r.bake_ms;
  state.counters["write_ms"] = r.write_ms;
}
BENCHMARK(BM_BearWalkExportGlb)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);  // the document is a QObject with an undo stack
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
