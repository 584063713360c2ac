# End-to-end tests of gprot: OCCT's bits (when OpenCASCADE is found), the seed example, bad input, the
# escaping of input quoted in messages, a batch of a million lines in constant memory, and the documentation.
# The properties of the fuzz target (fuzz/gprot/) over its committed seed corpus and regressions, built
# without libFuzzer: a finding kept in fuzz/gprot/regressions/ stays a regular test.
add_executable(gprot_fuzz_replay ${PROJECT_SOURCE_DIR}/fuzz/gprot/Fuzz_Target.cxx
                                 ${PROJECT_SOURCE_DIR}/fuzz/gprot/Replay_Main.cxx)
target_link_libraries(gprot_fuzz_replay PRIVATE gprot_core)
target_compile_options(gprot_fuzz_replay PRIVATE ${TKMATHLITE_FP_FLAGS} -Wall -Wextra)
add_test(NAME gprot.fuzz_corpus_replay
  COMMAND gprot_fuzz_replay ${PROJECT_SOURCE_DIR}/fuzz/gprot/corpus ${PROJECT_SOURCE_DIR}/fuzz/gprot/regressions)

find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "gprot: python3 not found, end-to-end tests skipped")
  return()
endif()

set(GPROT_TEST_DIR ${CMAKE_CURRENT_SOURCE_DIR})

if(NOT OpenCASCADE_FOUND AND TKMATHLITE_BUILD_COMPARE)
  find_package(OpenCASCADE CONFIG QUIET)
endif()
if(OpenCASCADE_FOUND)
  # The oracle: the same conversions computed by the real OCCT.
  add_executable(gprot_golden_occt gprot_golden_occt.cxx)
  target_include_directories(gprot_golden_occt PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_compile_options(gprot_golden_occt PRIVATE ${TKMATHLITE_FP_FLAGS} -Wno-deprecated-declarations)
  target_link_libraries(gprot_golden_occt PRIVATE TKMath TKernel)
  add_test(NAME gprot.same_bits_as_occt
    COMMAND Python3::Interpreter ${GPROT_TEST_DIR}/run_golden.py $<TARGET_FILE:gprot>
            $<TARGET_FILE:gprot_golden_occt> ${CMAKE_CURRENT_BINARY_DIR}/golden)
else()
  message(STATUS "gprot: OpenCASCADE not found, the comparison of gprot with OCCT is skipped")
endif()

add_test(NAME gprot.seed_example
  COMMAND Python3::Interpreter ${GPROT_TEST_DIR}/run_seed.py $<TARGET_FILE:gprot> ${GPROT_TEST_DIR}/seed_example.expected)
add_test(NAME gprot.bad_input
  COMMAND Python3::Interpreter ${GPROT_TEST_DIR}/run_bad_input.py $<TARGET_FILE:gprot>)
add_test(NAME gprot.messages_escape_input
  COMMAND Python3::Interpreter ${GPROT_TEST_DIR}/run_escaping.py $<TARGET_FILE:gprot>)
# Peak RSS bounds in KiB: gprot needs about 4 MiB; ASan's shadow memory and quarantine need far more.
if(TKMATHLITE_SANITIZE)
  set(GPROT_RSS_BOUNDS 1048576 65536)
else()
  set(GPROT_RSS_BOUNDS 8192 1024)
endif()
add_test(NAME gprot.batch_million_lines_constant_memory
  COMMAND Python3::Interpreter ${GPROT_TEST_DIR}/run_batch.py $<TARGET_FILE:gprot> 1000000 ${GPROT_RSS_BOUNDS})
add_test(NAME gprot.help_and_man_page
  COMMAND Python3::Interpreter ${GPROT_TEST_DIR}/run_docs.py $<TARGET_FILE:gprot> ${GPROT_TEST_DIR}/../gprot.1)
set_tests_properties(gprot.batch_million_lines_constant_memory PROPERTIES TIMEOUT 300)
