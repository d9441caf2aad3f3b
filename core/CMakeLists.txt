# zoo_core: everything except drawing and clicking. Never Qt.
file(GLOB ZOO_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB ZOO_CORE_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/zoo/*.h)
add_library(zoo_core STATIC ${ZOO_CORE_SOURCES} ${ZOO_CORE_HEADERS})
add_library(zoo::core ALIAS zoo_core)
target_include_directories(zoo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/generated)
target_compile_features(zoo_core PUBLIC cxx_std_20)
# OpenMesh's CMake config exports OpenMeshCore; Assimp exports assimp::assimp.
target_link_libraries(zoo_core
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json
  PRIVATE OpenMeshCore assimp::assimp TinyGLTF::TinyGLTF ZLIB::ZLIB embree Threads::Threads)
target_compile_definitions(zoo_core PRIVATE _USE_MATH_DEFINES)
