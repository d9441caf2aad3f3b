# libFuzzer targets (issue 15), opt-in: configure with clang and -DZOO_BUILD_FUZZ=ON, e.g.
#   CC=clang CXX=clang++ cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DZOO_BUILD_FUZZ=ON \
#       -DZOO_BUILD_UI=OFF -DZOO_BUILD_BENCH=OFF
#   cmake --build build/fuzz --target zoo_fuzz
#   build/fuzz/tests/fuzz/fuzz_mesh_off -max_total_time=60 CORPUS_DIR tests/data/bad/off
# (.ci/run runs each target for a bounded time, seeded with tests/data/bad/). zoo_core is built with
# -fsanitize=fuzzer-no-link,address,undefined so that the parsers' code is instrumented.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "ZOO_BUILD_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()
set(ZOO_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_compile_options(zoo_core PRIVATE -fsanitize=fuzzer-no-link ${ZOO_FUZZ_SANITIZERS})
target_link_options(zoo_core INTERFACE ${ZOO_FUZZ_SANITIZERS})

add_custom_target(zoo_fuzz)
function(zoo_fuzz_target name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE zoo::core)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/core/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${ZOO_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${ZOO_FUZZ_SANITIZERS})
  add_dependencies(zoo_fuzz ${name})
endfunction()

foreach(ext off obj ply stl)
  zoo_fuzz_target(fuzz_mesh_${ext} fuzz_mesh.cpp)
  target_compile_definitions(fuzz_mesh_${ext} PRIVATE ZOO_FUZZ_EXT="${ext}")
endforeach()
zoo_fuzz_target(fuzz_skeleton fuzz_skeleton.cpp)
zoo_fuzz_target(fuzz_text_files fuzz_text_files.cpp)
zoo_fuzz_target(fuzz_project fuzz_project.cpp)
