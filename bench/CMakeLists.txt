# Benchmarks: every member OCCT compiles out of line (and the hot inline products), the real OCCT and the
# clone timed side by side in one binary, tkml_bench, with Eigen as a third column where it has the same
# operation.
#
# Every case file bench/Bench_<Group>.cxx (Bench_Side.hxx says how one is written) is compiled twice, as the
# comparison cases are: against OCCT's headers (side "occt") and against inc/ with the clone in namespace
# tkml (side "clone"). Adding a class to the benchmark is adding such a file: they are globbed. The clone's
# sources are compiled a third time into that namespace, exactly as the shipped TKMathLite target is
# (tkmathlite_clone_library SHIPPED), so the clone side measures what a user of libTKMathLite.a gets.
# The case files are user code: the build type's flags plus TKMATHLITE_USER_FLAGS, and -flto with
# TKMATHLITE_USER_LTO (bench/run.sh builds one tree per user build this way).
find_package(benchmark CONFIG QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "TKMath-lite: Google Benchmark not found (apt-get install libbenchmark-dev), benchmarks skipped")
  return()
endif()
find_package(Eigen3 3.4 CONFIG QUIET)
if(Eigen3_FOUND)
  message(STATUS "TKMath-lite: benchmarks against OpenCASCADE ${OpenCASCADE_VERSION} and Eigen ${Eigen3_VERSION}")
else()
  message(STATUS "TKMath-lite: benchmarks against OpenCASCADE ${OpenCASCADE_VERSION}; "
                 "Eigen 3.4 not found (apt-get install libeigen3-dev), its column left out")
endif()

tkmathlite_clone_library(tkml_bench_clone_lib SHIPPED)

file(GLOB TKML_BENCH_CASE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Bench_*.cxx)
list(REMOVE_ITEM TKML_BENCH_CASE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/Bench_Main.cxx
     ${CMAKE_CURRENT_SOURCE_DIR}/Bench_Eigen.cxx)
tkmathlite_two_sided(tkml_bench SIDE_MACRO BENCH_SIDE SOURCES ${TKML_BENCH_CASE_FILES}
                     INCLUDES ${CMAKE_CURRENT_SOURCE_DIR} LIBRARIES benchmark::benchmark)
set(TKML_BENCH_OBJECTS $<TARGET_OBJECTS:tkml_bench_occt> $<TARGET_OBJECTS:tkml_bench_clone>)
if(Eigen3_FOUND)
  add_library(tkml_bench_eigen OBJECT Bench_Eigen.cxx)
  target_compile_definitions(tkml_bench_eigen PRIVATE BENCH_SIDE_EIGEN)
  target_include_directories(tkml_bench_eigen PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(tkml_bench_eigen PRIVATE benchmark::benchmark Eigen3::Eigen)
  tkmathlite_user_code(tkml_bench_eigen)
  list(APPEND TKML_BENCH_OBJECTS $<TARGET_OBJECTS:tkml_bench_eigen>)
endif()

add_executable(tkml_bench Bench_Main.cxx ${TKML_BENCH_OBJECTS})
target_include_directories(tkml_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tkml_bench PRIVATE benchmark::benchmark tkml_bench_clone_lib TKMath TKernel)
# Linked as the user code was compiled: with -flto in a TKMATHLITE_USER_LTO build. The library's objects carry
# no LTO code (TKMATHLITE_LTO is off), so, as OCCT's in libTKMath.so, its members stay calls.
tkmathlite_user_code(tkml_bench)

# Every gp function OCCT's library exports has a case (bench/covers_out_of_line.py says how names are matched).
add_test(NAME bench.covers_out_of_line_members
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/covers_out_of_line.py $<TARGET_FILE:tkml_bench>
          $<TARGET_FILE:TKMath>)
add_subdirectory(batch)
