# Thin executables. zooworld-cli: headless, core only. zooworld: the editor (ui/).
file(GLOB ZOO_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(zooworld-cli ${ZOO_CLI_SOURCES})
target_link_libraries(zooworld-cli PRIVATE zoo::core nlohmann_json::nlohmann_json)

if(ZOO_BUILD_UI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/editor/main.cpp)
  add_executable(zooworld editor/main.cpp)
  target_link_libraries(zooworld PRIVATE zoo::ui)
endif()
