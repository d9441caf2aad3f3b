# `cmake --install` and `cpack -G DEB`: the two programs, the desktop entry and icon, the shaders and other
# resources, the docs and the examples (with the zoo meshes when examples/fetch_zoo.sh has extracted them).
include(GNUInstallDirs)

install(TARGETS zooworld-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET zooworld)
  install(TARGETS zooworld RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # The entry's Exec=zooworld and Icon=zooworld name what is installed here.
  install(FILES ${PROJECT_SOURCE_DIR}/resources/zooworld.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/zooworld.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  # The editor has its shaders compiled in (resources/zooworld.qrc); the sources ship for reference.
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/shaders DESTINATION ${CMAKE_INSTALL_DATADIR}/zooworld)
endif()
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/zooworld/examples
        PATTERN "*.swp" EXCLUDE)

set(CPACK_PACKAGE_NAME zooworld)
set(CPACK_PACKAGE_VENDOR "ZooWorld")
set(CPACK_PACKAGE_CONTACT "ZooWorld developers <zooworld@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Pose and animate animal meshes with skeleton-based ARAP deformation")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_INSTALL_DIRECTORY zooworld)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# dpkg-shlibdeps (dpkg-dev) computes Depends from the binaries' shared libraries.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
string(CONCAT CPACK_DEBIAN_PACKAGE_DESCRIPTION
  "ZooWorld loads an animal mesh, gives it a skeleton, poses it by dragging handles (skeleton-based "
  "As-Rigid-As-Possible deformation driving linear or dual-quaternion skinning), keys poses on a timeline "
  "and exports the animation to glTF 2.0 and FBX. zooworld is the editor, zooworld-cli the command line.")
include(CPack)
