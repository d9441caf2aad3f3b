# Tests: GoogleTest for core (label "core"), CLI end-to-end (label "cli"), Qt tests for ui (label "ui").
find_package(GTest REQUIRED)
include(GoogleTest)

set(ZOO_TEST_DEFS
  ZOO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ZOO_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ZOO_ZOO_MESH_DIR="${PROJECT_SOURCE_DIR}/examples/zoo/meshes"
  ZOO_CLI_PATH="$<TARGET_FILE:zooworld-cli>")

# One executable per tests/core/*_test.cpp.
file(GLOB ZOO_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp)
foreach(src ${ZOO_CORE_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE zoo::core GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE ${ZOO_TEST_DEFS})
  gtest_discover_tests(${name} PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)
endforeach()

# The portable kernels (core/src/simd4.h) on a CPU that runs the AVX2 ones: the kernels' tests again with
# ZOO_SIMD=portable.
foreach(t arap_test supernodal_ldlt_test skinning_test)
  if(TARGET ${t})
    add_test(NAME portable_simd.${t} COMMAND ${t})
    set_tests_properties(portable_simd.${t} PROPERTIES ENVIRONMENT ZOO_SIMD=portable LABELS core)
  endif()
endforeach()

# FBX export: fbx_export_test reads the files back with Assimp's importer; the "interop" test has Blender 3.4
# import them headless and compare the evaluated mesh with the project's own skinning (skipped without Blender).
if(TARGET fbx_export_test)
  target_link_libraries(fbx_export_test PRIVATE assimp::assimp)
endif()
find_program(ZOO_BLENDER_EXECUTABLE blender)
add_executable(fbx_blender_interop interop/fbx_blender_interop.cpp)
target_link_libraries(fbx_blender_interop PRIVATE zoo::core)
target_include_directories(fbx_blender_interop PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fbx_blender_interop PRIVATE ZOO_ZOO_MESH_DIR="${PROJECT_SOURCE_DIR}/examples/zoo/meshes")
add_test(NAME interop.blender_fbx
  COMMAND fbx_blender_interop "${ZOO_BLENDER_EXECUTABLE}" ${CMAKE_CURRENT_SOURCE_DIR}/interop/blender_fbx_check.py
          ${CMAKE_CURRENT_BINARY_DIR}/interop_fbx)
set_tests_properties(interop.blender_fbx PROPERTIES LABELS interop TIMEOUT 600 SKIP_RETURN_CODE 77)

# glTF export: gltf_export_test reads the files back with tinygltf; the "interop" tests run the Khronos
# glTF-Validator (npm gltf-validator in tools/node_modules, via node) on every export variant and have Blender
# 3.4 import the .glb files (each skipped when its tool is missing).
if(TARGET gltf_export_test)
  target_link_libraries(gltf_export_test PRIVATE TinyGLTF::TinyGLTF)
endif()
find_program(ZOO_NODE_EXECUTABLE node)
add_executable(gltf_interop interop/gltf_interop.cpp)
target_link_libraries(gltf_interop PRIVATE zoo::core)
target_include_directories(gltf_interop PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(gltf_interop PRIVATE ZOO_ZOO_MESH_DIR="${PROJECT_SOURCE_DIR}/examples/zoo/meshes")
add_test(NAME interop.gltf_validator
  COMMAND gltf_interop validate "${ZOO_NODE_EXECUTABLE}" ${CMAKE_CURRENT_SOURCE_DIR}/interop/validate_gltf.mjs
          ${CMAKE_CURRENT_BINARY_DIR}/interop_gltf_validator)
add_test(NAME interop.blender_gltf
  COMMAND gltf_interop blender "${ZOO_BLENDER_EXECUTABLE}" ${CMAKE_CURRENT_SOURCE_DIR}/interop/blender_gltf_check.py
          ${CMAKE_CURRENT_BINARY_DIR}/interop_gltf_blender)
set_tests_properties(interop.gltf_validator interop.blender_gltf PROPERTIES LABELS interop TIMEOUT 600 SKIP_RETURN_CODE 77)

# Rigged-asset import: a rig made in Blender 3.4 headless (armature + automatic weights) imports from its glTF and
# FBX exports with its bones, weights and motion (skipped without Blender).
add_executable(rig_import_interop interop/rig_import_interop.cpp)
target_link_libraries(rig_import_interop PRIVATE zoo::core nlohmann_json::nlohmann_json)
target_include_directories(rig_import_interop PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(rig_import_interop PRIVATE ZOO_ZOO_MESH_DIR="${PROJECT_SOURCE_DIR}/examples/zoo/meshes")
add_test(NAME interop.blender_rig_import
  COMMAND rig_import_interop "${ZOO_BLENDER_EXECUTABLE}" ${CMAKE_CURRENT_SOURCE_DIR}/interop/blender_rig_export.py
          ${CMAKE_CURRENT_BINARY_DIR}/interop_rig_import)
set_tests_properties(interop.blender_rig_import PROPERTIES LABELS interop TIMEOUT 600 SKIP_RETURN_CODE 77)

# CLI end-to-end tests run the real zooworld-cli binary.
file(GLOB ZOO_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp)
foreach(src ${ZOO_CLI_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE zoo::core GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE ${ZOO_TEST_DEFS})
  add_dependencies(${name} zooworld-cli)
  gtest_discover_tests(${name} PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)
endforeach()

# The hostile-input corpus (issue 15): tests/data/bad/ through every command that reads it.
add_subdirectory(corpus)

# libFuzzer targets for every parser (opt-in, clang): tests/fuzz/CMakeLists.txt.
option(ZOO_BUILD_FUZZ "Build the libFuzzer targets (clang; zoo_core instrumented with ASan + UBSan)" OFF)
if(ZOO_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

if(ZOO_BUILD_UI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(ui)
endif()

if(ZOO_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Point cache: Blender 3.4's Mesh Cache modifier plays `zooworld-cli export -o NAME.pc2 --refine N` and matches
# the refined OBJ sequence of the same frames (skipped without Blender).
add_test(NAME interop.blender_pc2
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/interop/blender_pc2_check.sh "${ZOO_BLENDER_EXECUTABLE}"
          $<TARGET_FILE:zooworld-cli> ${PROJECT_SOURCE_DIR}/examples/zoo/bear_walk.zoo
          ${CMAKE_CURRENT_BINARY_DIR}/interop_pc2 ${CMAKE_CURRENT_SOURCE_DIR}/interop/blender_pc2_check.py)
set_tests_properties(interop.blender_pc2 PROPERTIES LABELS interop TIMEOUT 600 SKIP_RETURN_CODE 77)

# The animated zoo (issue 13): scripts/make_zoo.sh regenerates every gait project of examples/zoo/gaits/ into the
# build tree (rig, automatic skeletons, gaits), exports each to .glb and .fbx, validates every .glb with the
# Khronos glTF-Validator and imports all 34 files in one Blender 3.4 process (bone count, the gait's frame count,
# a moving skinned mesh); any failure fails the test (skipped without node, the validator or Blender).
add_test(NAME interop.zoo_gaits
  COMMAND ${CMAKE_COMMAND} -E env ZOO_REQUIRE_CHECKS=1 ZOO_CLI=$<TARGET_FILE:zooworld-cli>
          ZOO_BLENDER=${ZOO_BLENDER_EXECUTABLE} ZOO_NODE=${ZOO_NODE_EXECUTABLE}
          bash ${PROJECT_SOURCE_DIR}/scripts/make_zoo.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/interop_zoo_gaits)
set_tests_properties(interop.zoo_gaits PROPERTIES LABELS interop TIMEOUT 900 SKIP_RETURN_CODE 77)

# Install and package: cmake --install into a temporary prefix and cpack -G DEB, then run what they installed.
if(ZOO_BUILD_UI AND TARGET zooworld)
  add_test(NAME install.prefix_and_deb
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_VERSION})
  set_tests_properties(install.prefix_and_deb PROPERTIES LABELS install TIMEOUT 600)
endif()
