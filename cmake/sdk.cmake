# The installable SDK: `cmake --install build --prefix P` puts the public headers, libadvat,
# the advat program, the world conformance harness and a CMake package into P, so that an
# out-of-tree plugin builds with
#   find_package(advat REQUIRED)
#   target_link_libraries(myplugin PRIVATE advat::sdk)
# (examples/plugin/ is one, built against an installed prefix by tests/sdk/). A program that
# runs experiments links advat::lab (libadvat_lab, the experiment layer) instead.
include(CMakePackageConfigHelpers)

set(ADVAT_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/advat)

# What a plugin links: libadvat (the one the loading advat process already has: same
# soname, so the loader shares it), the public headers and C++20.
add_library(advat_sdk INTERFACE)
target_link_libraries(advat_sdk INTERFACE advat_core)
target_compile_features(advat_sdk INTERFACE cxx_std_20)
set_target_properties(advat_sdk PROPERTIES EXPORT_NAME sdk)
add_library(advat::sdk ALIAS advat_sdk)

set_target_properties(advat_core PROPERTIES EXPORT_NAME core)
# libadvat_lab finds libadvat beside it wherever the prefix is moved.
set_target_properties(advat_lab PROPERTIES INSTALL_RPATH "$ORIGIN")
# The installed program finds the installed libadvat wherever the prefix is moved.
file(RELATIVE_PATH advat_bin_to_lib ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
set_target_properties(advat PROPERTIES INSTALL_RPATH "$ORIGIN/${advat_bin_to_lib}")

install(TARGETS advat_core advat_lab advat_sdk advat EXPORT advatTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY core/include/advat lab/include/advat DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
install(EXPORT advatTargets NAMESPACE advat:: DESTINATION ${ADVAT_CMAKE_INSTALL_DIR})

# The conformance harness needs GoogleTest, so it exists only in a build with tests; it is a
# separate export set so that a plugin without tests does not need GoogleTest.
if(TARGET advat_conformance)
  install(TARGETS advat_conformance EXPORT advatConformanceTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(FILES tests/world_conformance.h tests/allocation_counter.h
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/advat/testing)
  install(EXPORT advatConformanceTargets NAMESPACE advat::
          DESTINATION ${ADVAT_CMAKE_INSTALL_DIR})
endif()

configure_package_config_file(cmake/advatConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/advatConfig.cmake
                              INSTALL_DESTINATION ${ADVAT_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/advatConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/advatConfig.cmake ${PROJECT_BINARY_DIR}/advatConfigVersion.cmake
        DESTINATION ${ADVAT_CMAKE_INSTALL_DIR})
