# zoo_ui: the Qt6 editor library (document, undo commands, viewport, panels, main window).
# Public headers ui/include/zoo/ui/NAME.h, sources ui/src/NAME.cpp, both globbed; shaders and icons come from
# resources/zooworld.qrc (compiled in with AUTORCC).
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets)

file(GLOB ZOO_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB ZOO_UI_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/zoo/ui/*.h)
set(ZOO_UI_RESOURCES ${PROJECT_SOURCE_DIR}/resources/zooworld.qrc)

# An OBJECT library would lose the resources' static initialiser in a static link; a STATIC library with the
# .qrc compiled in needs Q_INIT_RESOURCE, which zoo::ui::initResources() does (called by MainWindow/Viewport).
add_library(zoo_ui STATIC ${ZOO_UI_SOURCES} ${ZOO_UI_HEADERS} ${ZOO_UI_RESOURCES})
add_library(zoo::ui ALIAS zoo_ui)
set_target_properties(zoo_ui PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(zoo_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(zoo_ui PUBLIC cxx_std_20)
target_link_libraries(zoo_ui
  PUBLIC zoo::core Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets)
target_compile_definitions(zoo_ui PUBLIC QT_NO_KEYWORDS)
