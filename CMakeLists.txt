cmake_minimum_required(VERSION 3.25)
project(ZooWorld VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ZOO_BUILD_UI "Build the Qt6 editor (ui/ and app/editor)" ON)
option(ZOO_BUILD_TESTS "Build the tests" ON)
option(ZOO_BUILD_BENCH "Build the benchmarks (tests/bench)" ON)
# Portable by default (the x86-64 baseline, or whatever the compiler targets elsewhere): the hot kernels
# (ARAP rotation fit and local step, back-substitution, skinning) carry an AVX2 + FMA copy chosen at run
# time (core/src/simd4.h). ON: the whole build for x86-64-v3 (AVX2 + FMA; x86-64 only), no dispatch.
option(ZOO_NATIVE "Compile everything for x86-64-v3 (runs only on AVX2 + FMA CPUs)" OFF)
option(ZOO_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(ZOO_CCACHE "Compile through ccache when it is installed (scripts/setup.sh installs it)" ON)

# ccache: paths are rewritten relative to the source folder, so clones in other folders (CI's fresh clone,
# git worktrees) hit the same cache.
if(ZOO_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(ZOO_CCACHE_PROGRAM ccache)
  if(ZOO_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
        CCACHE_NOHASHDIR=1 CCACHE_SLOPPINESS=pch_defines,time_macros ${ZOO_CCACHE_PROGRAM})
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(ZooWarnings)

# The version: project(VERSION) above, for C++ through a generated header (#include "zoo/version.h").
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.h.in ${PROJECT_BINARY_DIR}/generated/zoo/version.h @ONLY)

if(ZOO_NATIVE)
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
    add_compile_options(-march=x86-64-v3)
  else()
    message(WARNING "ZOO_NATIVE is for x86-64 (-march=x86-64-v3); ignored on ${CMAKE_SYSTEM_PROCESSOR}")
  endif()
endif()
if(ZOO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency is a Debian package (scripts/setup.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
find_package(assimp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(ZLIB REQUIRED)
find_package(OpenMP REQUIRED)
find_package(embree 3 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(core)
add_subdirectory(app)
if(ZOO_BUILD_UI)
  add_subdirectory(ui)
endif()

if(ZOO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

zoo_apply_warnings_everywhere()
include(ZooInstall)
