# Usage examples: OCCT user code that builds unchanged against TKMath-lite.
file(GLOB TKMATHLITE_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cxx)
foreach(aSource ${TKMATHLITE_EXAMPLES})
  get_filename_component(aName ${aSource} NAME_WE)
  add_executable(example_${aName} ${aSource})
  target_link_libraries(example_${aName} PRIVATE TKMathLite::TKMathLite)
  add_test(NAME example.${aName} COMMAND example_${aName})
endforeach()

# Linked against libTKMathLite.a alone: the C++ runtime, libm and libc are all it may need.
# (Not under the sanitizers: they add their own runtime libraries to every program.)
foreach(aSource ${TKMATHLITE_EXAMPLES})
  if(TKMATHLITE_SANITIZE)
    break()
  endif()
  get_filename_component(aName ${aSource} NAME_WE)
  add_test(NAME example.${aName}_needs_only_libstdcxx_and_libm
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:example_${aName}> -P ${PROJECT_SOURCE_DIR}/cmake/CheckNeeded.cmake)
endforeach()
