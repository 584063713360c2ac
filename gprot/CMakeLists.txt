# gprot: the rotation-conversion command (see gprot.1). Built on TKMath-lite alone; installed with the package.
option(TKMATHLITE_BUILD_GPROT "Build the gprot rotation-conversion command" ON)
if(NOT TKMATHLITE_BUILD_GPROT)
  return()
endif()

add_executable(gprot gprot.cxx GprotRotation.cxx GprotFormat.cxx)
target_link_libraries(gprot PRIVATE TKMathLite::TKMathLite)
target_compile_options(gprot PRIVATE ${TKMATHLITE_FP_FLAGS} -Wall -Wextra)
target_compile_definitions(gprot PRIVATE GPROT_VERSION="${PROJECT_VERSION}")

if(TKMATHLITE_INSTALL)
  include(GNUInstallDirs)
  install(TARGETS gprot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES gprot.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()

if(TKMATHLITE_BUILD_TESTS AND BUILD_TESTING)
  add_subdirectory(test)
endif()
