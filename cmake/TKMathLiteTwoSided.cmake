# Two-sided builds: the same source compiled against OCCT's headers and against inc/, so that the real OCCT and
# the clone run side by side in one process (the comparison suite, the benchmarks, the fuzz target).
#
# The clone's side lives in namespace tkml: its headers are read with TKMATHLITE_NAMESPACE=tkml and the
# library's sources are compiled a second time into that namespace, so no symbol is defined twice and no inline
# function of one library can silently stand in for the other's.

set(TKMATHLITE_CLONE_NAMESPACE tkml)

# tkmathlite_clone_library(<target> [SHIPPED] [OPTIONS <options>...] [DEFINITIONS <definitions>...])
#   A static library of the library's sources in namespace tkml. SHIPPED: compiled exactly as the shipped
#   TKMathLite target (options, link-time optimisation), so that what is compared or timed is what users get.
function(tkmathlite_clone_library theTarget)
  cmake_parse_arguments(PARSE_ARGV 1 anArg "SHIPPED" "" "OPTIONS;DEFINITIONS")
  add_library(${theTarget} STATIC ${TKMATHLITE_SOURCES})
  target_include_directories(${theTarget} PRIVATE ${PROJECT_SOURCE_DIR}/inc ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(${theTarget} PRIVATE TKMATHLITE_NAMESPACE=${TKMATHLITE_CLONE_NAMESPACE}
                             ${TKMATHLITE_LIBRARY_DEFINITIONS} ${anArg_DEFINITIONS})
  if(anArg_SHIPPED)
    tkmathlite_library_build_settings(${theTarget})
  endif()
  target_compile_options(${theTarget} PRIVATE ${anArg_OPTIONS})
endfunction()

# tkmathlite_user_code(<target>)
#   Compiles <target> as the user-side code of the two-sided programs is compiled: the build type's flags plus
#   TKMATHLITE_USER_FLAGS, -flto with TKMATHLITE_USER_LTO, TKMATHLITE_USER_CXX_STANDARD. tkmathlite_two_sided uses
#   it for both sides; code of a third party beside them (the benchmarks' Eigen cases) uses it too.
function(tkmathlite_user_code theTarget)
  target_compile_options(${theTarget} PRIVATE ${TKMATHLITE_USER_FLAGS})
  if(TKMATHLITE_USER_LTO)
    set_target_properties(${theTarget} PROPERTIES INTERPROCEDURAL_OPTIMIZATION ON)
  endif()
  if(TKMATHLITE_USER_CXX_STANDARD)
    set_target_properties(${theTarget} PROPERTIES CXX_STANDARD ${TKMATHLITE_USER_CXX_STANDARD})
  endif()
endfunction()

# tkmathlite_two_sided(<prefix> SIDE_MACRO <name> SOURCES <files>... [INCLUDES <dirs>...]
#                      [DEFINITIONS <definitions>...] [OPTIONS <options>...] [LIBRARIES <libraries>...] [NO_USER_FLAGS])
#   <prefix>_occt and <prefix>_clone: OBJECT libraries of the same sources, compiled against OCCT's headers
#   (with <name>_OCCT defined) and against inc/ with the clone in namespace tkml (<name>_CLONE defined).
#   Both get the user-side settings (TKMATHLITE_USER_FLAGS, _USER_LTO, _USER_CXX_STANDARD) unless NO_USER_FLAGS.
function(tkmathlite_two_sided thePrefix)
  cmake_parse_arguments(PARSE_ARGV 1 anArg "NO_USER_FLAGS" "SIDE_MACRO" "SOURCES;INCLUDES;DEFINITIONS;OPTIONS;LIBRARIES")
  foreach(aSide occt clone)
    set(aTarget ${thePrefix}_${aSide})
    add_library(${aTarget} OBJECT ${anArg_SOURCES})
    string(TOUPPER ${aSide} aSideUpper)
    target_compile_definitions(${aTarget} PRIVATE ${anArg_SIDE_MACRO}_${aSideUpper} ${anArg_DEFINITIONS})
    target_compile_options(${aTarget} PRIVATE ${anArg_OPTIONS})
    if(anArg_LIBRARIES)
      target_link_libraries(${aTarget} PRIVATE ${anArg_LIBRARIES})
    endif()
    if(NOT anArg_NO_USER_FLAGS)
      tkmathlite_user_code(${aTarget})
    endif()
  endforeach()
  target_include_directories(${thePrefix}_occt PRIVATE ${anArg_INCLUDES})
  target_include_directories(${thePrefix}_occt SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  # OCCT 7.6.3's headers use std::iterator, deprecated since C++17.
  target_compile_options(${thePrefix}_occt PRIVATE -Wno-deprecated-declarations)
  target_include_directories(${thePrefix}_clone PRIVATE ${anArg_INCLUDES} ${PROJECT_SOURCE_DIR}/inc)
  target_compile_definitions(${thePrefix}_clone PRIVATE TKMATHLITE_NAMESPACE=${TKMATHLITE_CLONE_NAMESPACE})
endfunction()
