# Benchmarks (Google Benchmark). Not part of the test run: `build/release/tests/bench/zoo_bench`.
find_package(benchmark REQUIRED)
file(GLOB ZOO_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(zoo_bench ${ZOO_BENCH_SOURCES})
target_link_libraries(zoo_bench PRIVATE zoo::core benchmark::benchmark OpenMeshCore OpenMeshTools)
target_include_directories(zoo_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(zoo_bench PRIVATE ZOO_ZOO_MESH_DIR="${PROJECT_SOURCE_DIR}/examples/zoo/meshes"
  ZOO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# CGAL's ARAP (Surface_mesh_deformation) runs beside ours when CGAL is installed.
find_package(CGAL QUIET)
if(CGAL_FOUND)
  target_link_libraries(zoo_bench PRIVATE CGAL::CGAL)
  target_compile_definitions(zoo_bench PRIVATE ZOO_HAVE_CGAL=1)
endif()
