# Editor tests (label "ui"). GoogleTest with a QApplication (ui_test_main.cpp) and QtTest's input helpers.
#   ui_document_test, ui_main_window_test: no display needed (QT_QPA_PLATFORM=offscreen).
#   ui_viewport_test: a real window with OpenGL 3.3 core; run under Xvfb when there is no DISPLAY
#   (run_with_display.sh); Mesa's llvmpipe gives OpenGL 4.5 core there.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test Widgets OpenGLWidgets)

set(ZOO_UI_TEST_DEFS ${ZOO_TEST_DEFS} ZOO_EDITOR_PATH="$<TARGET_FILE:zooworld>")

function(zoo_ui_test name offscreen)
  add_executable(${name} ${name}.cpp ui_test_main.cpp)
  target_link_libraries(${name} PRIVATE zoo::ui Qt6::Test GTest::gtest)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/.. ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE ${ZOO_UI_TEST_DEFS} ZOO_UI_TEST_OFFSCREEN=${offscreen})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
endfunction()

zoo_ui_test(ui_document_test 1)
gtest_discover_tests(ui_document_test PROPERTIES LABELS ui ENVIRONMENT QT_QPA_PLATFORM=offscreen DISCOVERY_TIMEOUT 60)

zoo_ui_test(ui_main_window_test 1)
gtest_discover_tests(ui_main_window_test PROPERTIES LABELS ui ENVIRONMENT QT_QPA_PLATFORM=offscreen DISCOVERY_TIMEOUT 60)

zoo_ui_test(ui_rig_test 1)
gtest_discover_tests(ui_rig_test PROPERTIES LABELS ui ENVIRONMENT QT_QPA_PLATFORM=offscreen DISCOVERY_TIMEOUT 60)

zoo_ui_test(ui_export_test 1)
target_link_libraries(ui_export_test PRIVATE assimp::assimp)  # reads the exported .glb / .fbx back
gtest_discover_tests(ui_export_test PROPERTIES LABELS ui ENVIRONMENT QT_QPA_PLATFORM=offscreen DISCOVERY_TIMEOUT 60)

zoo_ui_test(ui_project_test 1)
gtest_discover_tests(ui_project_test PROPERTIES LABELS ui ENVIRONMENT QT_QPA_PLATFORM=offscreen DISCOVERY_TIMEOUT 60)

zoo_ui_test(ui_timeline_test 1)
gtest_discover_tests(ui_timeline_test PROPERTIES LABELS ui ENVIRONMENT QT_QPA_PLATFORM=offscreen DISCOVERY_TIMEOUT 60)
# The graph editor: a real X display (its screenshot shows the whole window, 3D view included).
zoo_ui_test(ui_graph_editor_test 0)
target_compile_definitions(ui_graph_editor_test PRIVATE ZOO_GRAPH_SHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_test(NAME ui_graph_editor_test
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_with_display.sh $<TARGET_FILE:ui_graph_editor_test>)
set_tests_properties(ui_graph_editor_test PROPERTIES LABELS ui TIMEOUT 300)
zoo_ui_test(ui_skeleton_edit_test 1)
gtest_discover_tests(ui_skeleton_edit_test PROPERTIES LABELS ui ENVIRONMENT QT_QPA_PLATFORM=offscreen DISCOVERY_TIMEOUT 60)
zoo_ui_test(ui_skeleton_authoring_test 1)
gtest_discover_tests(ui_skeleton_authoring_test PROPERTIES LABELS ui ENVIRONMENT QT_QPA_PLATFORM=offscreen DISCOVERY_TIMEOUT 60)
zoo_ui_test(ui_posing_test 1)
gtest_discover_tests(ui_posing_test PROPERTIES LABELS ui ENVIRONMENT QT_QPA_PLATFORM=offscreen DISCOVERY_TIMEOUT 60)
zoo_ui_test(ui_refine_test 1)
gtest_discover_tests(ui_refine_test PROPERTIES LABELS ui ENVIRONMENT QT_QPA_PLATFORM=offscreen DISCOVERY_TIMEOUT 60)

# One ctest entry for the whole binary: a single X server for all its tests.
zoo_ui_test(ui_viewport_test 0)
if(TARGET zooworld)
  add_dependencies(ui_viewport_test zooworld)  # its screenshot test runs the editor
endif()
add_test(NAME ui_viewport_test
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_with_display.sh $<TARGET_FILE:ui_viewport_test>)
set_tests_properties(ui_viewport_test PROPERTIES LABELS ui TIMEOUT 300)

# Weight paint mode, the Weights menu, File ▸ Open of rigged assets: mouse strokes on a shown viewport (Xvfb).
zoo_ui_test(ui_weight_paint_test 0)
add_test(NAME ui_weight_paint_test
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_with_display.sh $<TARGET_FILE:ui_weight_paint_test>)
set_tests_properties(ui_weight_paint_test PROPERTIES LABELS ui TIMEOUT 600)

# The view is never blank without a reason (issue 15): real OpenGL (Xvfb), and the screenshot command.
zoo_ui_test(ui_hostile_view_test 0)
if(TARGET zooworld)
  add_dependencies(ui_hostile_view_test zooworld)
endif()
add_test(NAME ui_hostile_view_test
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_with_display.sh $<TARGET_FILE:ui_hostile_view_test>)
set_tests_properties(ui_hostile_view_test PROPERTIES LABELS ui TIMEOUT 300)

# Benchmarks of the editor's live paths (not tests): build-*/tests/ui/zoo_ui_bench
if(ZOO_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(zoo_ui_bench bench_ui.cpp bench_weight_paint.cpp)
  target_link_libraries(zoo_ui_bench PRIVATE zoo::ui benchmark::benchmark)
  target_compile_definitions(zoo_ui_bench PRIVATE ZOO_ZOO_MESH_DIR="${PROJECT_SOURCE_DIR}/examples/zoo/meshes"
                                                  ZOO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # The graph editor's repaint (offscreen): build-*/tests/ui/zoo_graph_editor_bench
  add_executable(zoo_graph_editor_bench bench_graph_editor.cpp)
  target_link_libraries(zoo_graph_editor_bench PRIVATE zoo::ui benchmark::benchmark)
endif()
