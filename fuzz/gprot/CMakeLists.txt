# The gprot fuzz target: libFuzzer's bytes choose gprot's options and are its batch input; gprot's line parser,
# conversions, formatting and batch loop run in-process and the target asserts properties of what they print
# (Fuzz_Target.cxx). Built with clang's libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer (every
# check, all fatal), over gprot's library sources (gprot/Gprot*.cxx) and TKMath-lite's, compiled here again
# with the same instrumentation, so that coverage guides the fuzzer through the library's branches too.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TKMATHLITE_BUILD_FUZZ needs clang++ (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(TKML_FUZZ_GPROT_SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=all)
set(TKML_FUZZ_GPROT_FLAGS ${TKMATHLITE_FP_FLAGS} -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link
    ${TKML_FUZZ_GPROT_SANITIZE})

add_library(tkml_fuzz_gprot_tkml STATIC ${TKMATHLITE_SOURCES})
target_include_directories(tkml_fuzz_gprot_tkml PUBLIC ${PROJECT_SOURCE_DIR}/inc PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(tkml_fuzz_gprot_tkml PRIVATE ${TKMATHLITE_LIBRARY_DEFINITIONS})
target_compile_options(tkml_fuzz_gprot_tkml PRIVATE ${TKML_FUZZ_GPROT_FLAGS})

file(GLOB TKML_FUZZ_GPROT_CORE CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/gprot/Gprot*.cxx)
add_executable(tkml_fuzz_gprot Fuzz_Target.cxx ${TKML_FUZZ_GPROT_CORE})
target_include_directories(tkml_fuzz_gprot PRIVATE ${PROJECT_SOURCE_DIR}/gprot)
target_compile_options(tkml_fuzz_gprot PRIVATE ${TKML_FUZZ_GPROT_FLAGS} -Wall -Wextra)
# The target's own checks (JSON reader, column splitting, the model) are sanitized but not traced for coverage:
# their branches would only add noise to the guidance, and their comparison tracing took a third of the time.
set_source_files_properties(Fuzz_Target.cxx PROPERTIES COMPILE_OPTIONS -fno-sanitize-coverage=trace-pc-guard,trace-cmp,indirect-calls,pc-table,inline-8bit-counters)
target_link_options(tkml_fuzz_gprot PRIVATE -fsanitize=fuzzer ${TKML_FUZZ_GPROT_SANITIZE})
target_link_libraries(tkml_fuzz_gprot PRIVATE tkml_fuzz_gprot_tkml)
