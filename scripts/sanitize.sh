#!/usr/bin/env bash
# CI's sanitizer and fuzzing steps (issue 15; docs/reliability.md), in one clang tree, build/asan: the "asan"
# preset (AddressSanitizer + UndefinedBehaviorSanitizer, no benchmarks; here with the editor) with the libFuzzer targets,
# so that zoo_core is compiled once for all the steps:
#   1. the core tests (label "core") under ASan + UBSan (one slow suite: a subset, see below), then
#      the editor tests (label "ui") under ASan + UBSan on a virtual X server;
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
cmake --preset asan -DCMAKE_CXX_COMPILER="$(command -v clang++)" -DZOO_BUILD_FUZZ=ON -DZOO_BUILD_UI="$([ "${ZOO_SANITIZE_UI:-1}" = 1 ] && echo ON || echo OFF)" >/dev/null
# Every core test program runs under ASan + UBSan, all of their tests but one parameterised suite:
#   gait_test: each Zoo/GaitOnAnimal case bakes loop-settling walks or trots on one zoo animal, about 12 s of
#     CPU per case under ASan (measured: the cow's two, 120 s of CPU with Gait.EveryGaitBakesOnTheTestQuadruped);
#     the same code runs for every animal, so the cow's two cases and the Gait suite run here (the other twelve
#     cases would add 2.5 minutes) and all of them in the release suite.
# (The nine other programs once left out all pass under ASan + UBSan, measured on this tree; the slowest are
# auto_skeleton_test, arap_zoo_test and surface_refine_test, 25-120 s of CPU each.)
# ctest names of gtest's parameterised cases: PREFIX/SUITE.TEST/PARAM, then "  # GetParam() = ...".
asan_subset_suites='Zoo/GaitOnAnimal'
asan_kept_cases='Zoo/GaitOnAnimal\.[A-Za-z]+/cow_0'
targets=(zooworld-cli corpus_test zoo_fuzz)
for src in tests/core/*_test.cpp; do targets+=("$(basename "$src" .cpp)"); done
# The editor tests (label "ui") under ASan + UBSan, under Xvfb (ZOO_SANITIZE_UI=0 leaves them, and the editor,
# out of build/asan). Every ui test program runs, all of its tests. Measured on the shared 2-core machine (load 5-7
# from the other engineers' builds): building the editor part of build/asan (zoo_ui, 15 test programs, the editor)
# cold at -j1 took 29 min of wall time, about 9 min of CPU (4 files timed); the tests took 3.4-5.6 min at -j2
# (ui_viewport_test, one ctest entry, the longest: 3.7 min). docs/reliability.md has the numbers.
with_ui="${ZOO_SANITIZE_UI:-1}"
if [ "$with_ui" = 1 ]; then
  for src in tests/ui/ui_*_test.cpp; do targets+=("$(basename "$src" .cpp)"); done
  targets+=(zooworld)
fi
step "build ${#targets[@]} targets"
cmake --build build/asan --target "${targets[@]}"

# Leaks are findings too; a sanitizer report stops the process (exit status != 0).
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
step "core tests under ASan + UBSan"
ctest --preset asan -j2 -E "^(${asan_subset_suites})\\."
ctest --preset asan -j2 -R "^(${asan_kept_cases})( |$)"  # a discovered name goes on with "  # GetParam() = ..."
if [ "$with_ui" = 1 ]; then
  step "editor tests under ASan + UBSan (Xvfb; Qt's, Mesa's and fontconfig's own caches: scripts/lsan_qt.supp)"
  export LSAN_OPTIONS="suppressions=$here/scripts/lsan_qt.supp:print_suppressions=0"
  # Mesa loads its driver (swrast_dri.so, which links libLLVM) with dlopen and unloads it when the display
  # closes, before LeakSanitizer reports at exit: the driver's own allocations then have their frames in
  # "<unknown module>", which no suppression can name (measured: 1 MB in 4 blocks in every test program that
  # shows a window, and in the editor). Preloading the driver keeps it mapped (dlclose only drops the count
  # to the preload's), so those leaks are named swrast_dri.so and suppressed like the rest of Mesa's. Our code
  # is linked statically into every test program and the editor, never in an unloaded module.
  mesa_driver="$(ls /usr/lib/*/dri/swrast_dri.so /usr/lib64/dri/swrast_dri.so 2>/dev/null | head -n 1 || true)"
  # Not corpus.editor (label "ui" too): ~250 starts of the ASan editor; the release suite runs it.
  ui_tests=(env ${mesa_driver:+LD_PRELOAD="$mesa_driver"} ctest --test-dir build/asan -L '^ui$' -E '^corpus\.editor$'
    -j2 --output-on-failure)
  if [ -n "${DISPLAY:-}" ]; then
    "${ui_tests[@]}"
  else
    xvfb-run -a -s "-screen 0 1280x1024x24" "${ui_tests[@]}"
  fi
  unset LSAN_OPTIONS
fi
step "hostile-input corpus through the CLI under ASan + UBSan"
ctest --test-dir build/asan -R '^corpus\.cli$' --output-on-failure
step "libFuzzer targets, ${seconds} s each"
bash tests/fuzz/run_fuzzers.sh build/asan/tests/fuzz "$seconds"
step "done"
