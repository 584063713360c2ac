# Benchmarks: every member OCCT compiles out of line (and the hot inline products), the real OCCT and
# the clone timed side by side in one binary per group of cases (tkml_bench: "core",
# tkml_bench_coverage: "coverage").
#
# Bench_Cases.cxx is compiled twice per group, as the comparison cases are: against OCCT's headers (side
# "occt") and against inc/ with the clone in namespace tkml (side "clone"). The clone's sources are compiled
# a third time into that namespace, with exactly the compile options and link-time optimisation of the
# shipped TKMathLite target, so the clone side measures what a user of libTKMathLite.a gets.
find_package(benchmark CONFIG QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "TKMath-lite: Google Benchmark not found (apt-get install libbenchmark-dev), benchmarks skipped")
  return()
endif()
message(STATUS "TKMath-lite: benchmarks against OpenCASCADE ${OpenCASCADE_VERSION}")

tkmathlite_clone_library(tkml_bench_clone_lib SHIPPED)

# The benchmark bodies, once per side and group: tkml_bench holds the "core" cases, tkml_bench_coverage
# the "coverage" ones (Bench_Cases.cxx says why they are apart). User code is compiled as a user would:
# the build type's flags and no others (TKMATHLITE_USER_FLAGS adds some), and link-time optimisation when the
# library ships with it (OCCT's side cannot profit: its members live in libTKMath.so).
foreach(TKML_BENCH_GROUP core coverage)
  if(TKML_BENCH_GROUP STREQUAL "core")
    set(TKML_BENCH_EXE tkml_bench)
    set(TKML_BENCH_GROUP_DEFINE BENCH_GROUP_CORE)
  else()
    set(TKML_BENCH_EXE tkml_bench_coverage)
    set(TKML_BENCH_GROUP_DEFINE BENCH_GROUP_COVERAGE)
  endif()

  tkmathlite_two_sided(${TKML_BENCH_EXE} SIDE_MACRO BENCH_SIDE SOURCES Bench_Cases.cxx
                       INCLUDES ${CMAKE_CURRENT_SOURCE_DIR} DEFINITIONS ${TKML_BENCH_GROUP_DEFINE}
                       LIBRARIES benchmark::benchmark)

  add_executable(${TKML_BENCH_EXE} Bench_Main.cxx $<TARGET_OBJECTS:${TKML_BENCH_EXE}_occt>
                 $<TARGET_OBJECTS:${TKML_BENCH_EXE}_clone>)
  target_include_directories(${TKML_BENCH_EXE} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${TKML_BENCH_EXE} PRIVATE benchmark::benchmark tkml_bench_clone_lib TKMath TKernel)
  if(TKMATHLITE_USER_LTO)
    # Linked as a user of the library would link them: with -flto when the library has it.
    set_target_properties(${TKML_BENCH_EXE} PROPERTIES INTERPROCEDURAL_OPTIMIZATION ON)
  endif()
endforeach()
