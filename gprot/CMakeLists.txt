# gprot: the rotation-conversion command (see gprot.1). Built on TKMath-lite alone; installed with the package.
option(TKMATHLITE_BUILD_GPROT "Build the gprot rotation-conversion command" ON)
if(NOT TKMATHLITE_BUILD_GPROT)
  return()
endif()

# Everything but the command line, in a library of its own (Gprot*.cxx; the fuzz target fuzz/gprot/ builds
# the same files with its sanitizers): forms and conversions, number formatting, quoting, records, batch.
file(GLOB GPROT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Gprot*.cxx)
add_library(gprot_core STATIC ${GPROT_CORE_SOURCES})
target_include_directories(gprot_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gprot_core PUBLIC TKMathLite::TKMathLite)
target_compile_options(gprot_core PRIVATE ${TKMATHLITE_FP_FLAGS} -Wall -Wextra)

add_executable(gprot gprot.cxx)
target_link_libraries(gprot PRIVATE gprot_core)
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
