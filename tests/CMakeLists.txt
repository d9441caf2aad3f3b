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

if(ZOO_BUILD_UI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(ui)
endif()

if(ZOO_BUILD_BENCH)
  add_subdirectory(bench)
endif()
