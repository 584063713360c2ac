# The batch benchmark, tkml_bench_batch: TKMathLite's batch functions against OCCT's members in a loop and
# against Eigen 3.4 on the same arrays of 10^3 and 10^6 points, with a plain copy of the same bytes as the
# memory-bandwidth reference (bench/batch/run.sh runs it, report.py makes the table). A binary of its own: its
# calls take milliseconds, which the per-call benchmark's callgrind pass cannot take.
tkmathlite_two_sided(tkml_bench_batch SIDE_MACRO BATCH_SIDE SOURCES BenchBatch_Cases.cxx
                     INCLUDES ${CMAKE_CURRENT_SOURCE_DIR} LIBRARIES benchmark::benchmark)
set(TKML_BENCH_BATCH_OBJECTS $<TARGET_OBJECTS:tkml_bench_batch_occt> $<TARGET_OBJECTS:tkml_bench_batch_clone>)
if(Eigen3_FOUND)
  add_library(tkml_bench_batch_eigen OBJECT BenchBatch_Eigen.cxx)
  target_link_libraries(tkml_bench_batch_eigen PRIVATE benchmark::benchmark Eigen3::Eigen)
  tkmathlite_user_code(tkml_bench_batch_eigen)
  list(APPEND TKML_BENCH_BATCH_OBJECTS $<TARGET_OBJECTS:tkml_bench_batch_eigen>)
endif()
add_executable(tkml_bench_batch BenchBatch_Main.cxx ${TKML_BENCH_BATCH_OBJECTS})
target_link_libraries(tkml_bench_batch PRIVATE benchmark::benchmark tkml_bench_clone_lib TKMath TKernel)
tkmathlite_user_code(tkml_bench_batch)
