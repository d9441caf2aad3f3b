#!/usr/bin/env bash
# CI's sanitizer and fuzzing steps (issue 15; docs/reliability.md), in one clang tree, build/asan: the "asan"
# preset (AddressSanitizer + UndefinedBehaviorSanitizer, no editor, no benchmarks) with the libFuzzer targets,
# so that zoo_core is compiled once for all three steps:
#   1. the core tests (label "core") under ASan + UBSan, but those listed below;
#   2. the hostile-input corpus through the CLI under ASan + UBSan (ctest corpus.cli, --relaxed: every check but
#      the CPU and memory bounds, which a sanitizer build exceeds by design);
#   3. every libFuzzer target for FUZZ_SECONDS (default 30), seeded with the corpus (tests/fuzz/run_fuzzers.sh).
# Only the targets these steps run are built (not the CLI's end-to-end tests or the interop tools).
# usage: scripts/sanitize.sh [FUZZ_SECONDS]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
seconds="${1:-30}"
step() { echo "== sanitize: $1 ($(date +%T))"; }

step "configure build/asan (clang, ASan + UBSan, libFuzzer targets)"
cmake --preset asan -DCMAKE_CXX_COMPILER="$(command -v clang++)" -DZOO_BUILD_FUZZ=ON >/dev/null
# The core tests run under ASan + UBSan: every tests/core/*_test but these (their suites are excluded below):
#   gait_test: its loop-settling bakes on the zoo animals take 8 minutes under ASan (bake() itself is covered
#     by animation_test);
#   not yet run under ASan on the merged tree (to be added once a run is clean): skeleton_edit_test,
#     bone_heat_test, supernodal_ldlt_test, intrinsic_delaunay_test, surface_refine_test, symmetry_test,
#     skeleton_anatomy_test, auto_skeleton_test, arap_zoo_test.
not_run=(gait_test skeleton_edit_test bone_heat_test supernodal_ldlt_test intrinsic_delaunay_test surface_refine_test
         symmetry_test skeleton_anatomy_test auto_skeleton_test arap_zoo_test)
not_run_suites="Gait|GaitOnAnimal|SkeletonEdit|SkeletonFit|BoneHeat|CholmodLdlt|SupernodalLdlt|IntrinsicDelaunay|WeightPolicy"
not_run_suites+="|JointBendTest|Pins|SurfaceRefine|SkeletonTemplate|Symmetry|VolumeSnap|SkeletonAnatomy|AutoSkeleton"
not_run_suites+="|ZooQuadruped|ZooArap|ZooArapRemedy"
targets=(zooworld-cli corpus_test zoo_fuzz)
for src in tests/core/*_test.cpp; do
  t="$(basename "$src" .cpp)"
  [[ " ${not_run[*]} " == *" $t "* ]] || targets+=("$t")
done
step "build ${#targets[@]} targets"
cmake --build build/asan --target "${targets[@]}"

# Leaks are findings too; a sanitizer report stops the process (exit status != 0).
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
step "core tests under ASan + UBSan"
# The programs not built are also rerun on the portable kernels as portable_simd.<program> (tests/CMakeLists.txt).
not_run_programs="$(IFS='|'; echo "${not_run[*]}")"
ctest --preset asan -j2 -E "^([A-Za-z0-9_]+/)?(${not_run_suites})\\.|_NOT_BUILT|^portable_simd\\.(${not_run_programs})$"
step "hostile-input corpus through the CLI under ASan + UBSan"
ctest --test-dir build/asan -R '^corpus\.cli$' --output-on-failure
step "libFuzzer targets, ${seconds} s each"
bash tests/fuzz/run_fuzzers.sh build/asan/tests/fuzz "$seconds"
step "done"
