# Install rules: the headers, libTKMathLite.a, a CMake package (TKMathLite::TKMathLite, with a version
# file) and a pkg-config file. Included from the top-level CMakeLists.txt after the TKMathLite target.
#
#   cmake --install build --prefix P
#     P/include/tkmathlite/*.hxx                  the public headers (the target's INSTALL_INTERFACE)
#     P/<libdir>/libTKMathLite.a
#     P/<libdir>/cmake/TKMathLite/                find_package(TKMathLite CONFIG)
#     P/<libdir>/pkgconfig/tkmathlite.pc          pkg-config --cflags --libs tkmathlite
#
# <libdir> is GNUInstallDirs' CMAKE_INSTALL_LIBDIR ("lib" for a prefix other than /usr).

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

if(NOT TKMATHLITE_INSTALL)
  return()
endif()

# Must match the INSTALL_INTERFACE include directory declared on the TKMathLite target.
set(TKMATHLITE_INSTALL_INCLUDEDIR include/tkmathlite)
set(TKMATHLITE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/TKMathLite)
set(TKMATHLITE_INSTALL_PKGCONFIGDIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

install(TARGETS TKMathLite EXPORT TKMathLiteTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${TKMATHLITE_HEADERS} DESTINATION ${TKMATHLITE_INSTALL_INCLUDEDIR})

install(EXPORT TKMathLiteTargets NAMESPACE TKMathLite:: FILE TKMathLiteTargets.cmake
  DESTINATION ${TKMATHLITE_INSTALL_CMAKEDIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/TKMathLiteConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/TKMathLiteConfig.cmake
  INSTALL_DESTINATION ${TKMATHLITE_INSTALL_CMAKEDIR}
  PATH_VARS TKMATHLITE_INSTALL_INCLUDEDIR)
# 0.x: a minor version may change the API, so only the same major.minor is accepted.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/TKMathLiteConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/TKMathLiteConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/TKMathLiteConfigVersion.cmake
  DESTINATION ${TKMATHLITE_INSTALL_CMAKEDIR})

# The pkg-config file names absolute paths, and the prefix is only known when installing
# (cmake --install --prefix P overrides the configured one), so it is written at install time.
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(TKMATHLITE_PC_LIBDIR_CODE "${CMAKE_INSTALL_LIBDIR}")
else()
  set(TKMATHLITE_PC_LIBDIR_CODE "\\\${prefix}/${CMAKE_INSTALL_LIBDIR}") # "${prefix}/lib" in the file
endif()
set(TKMATHLITE_PC_FILE ${CMAKE_CURRENT_BINARY_DIR}/tkmathlite.pc)
install(CODE "
  set(TKMATHLITE_PC_PREFIX \"\${CMAKE_INSTALL_PREFIX}\")
  set(TKMATHLITE_PC_LIBDIR \"${TKMATHLITE_PC_LIBDIR_CODE}\")
  set(TKMATHLITE_PC_INCLUDEDIR \"\\\${prefix}/${TKMATHLITE_INSTALL_INCLUDEDIR}\")
  set(PROJECT_VERSION \"${PROJECT_VERSION}\")
  set(PROJECT_DESCRIPTION \"${PROJECT_DESCRIPTION}\")
  configure_file(\"${CMAKE_CURRENT_LIST_DIR}/tkmathlite.pc.in\" \"${TKMATHLITE_PC_FILE}\" @ONLY)
")
install(FILES ${TKMATHLITE_PC_FILE} DESTINATION ${TKMATHLITE_INSTALL_PKGCONFIGDIR})
