# The differential fuzz target: libFuzzer picks a comparison case and feeds its input draws; every call runs
# on OCCT and on the clone in one process and the target aborts on the first difference.
#
# Same two-sided build as compare/CMakeLists.txt (the clone namespaced, every case file compiled against
# OCCT and against inc/), here with clang's libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TKMATHLITE_BUILD_FUZZ needs clang++ (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

file(GLOB TKML_FUZZ_CASES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/compare/*_compare.cxx)

# Two UBSan checks are off because the inputs that trip them are OCCT's own API contract, which the clone
# must reproduce: out-of-range gp_EulerSequence / gp_TrsfForm values (enum) are inputs on purpose, and
# RealToInt(NaN) casts NaN to int in OCCT's inline header as in ours (float-cast-overflow; x86-64 gives
# INT_MIN on both sides). Every other check stays on and is fatal.
# occt-ubsan-ignore.txt.in leaves one more check out of OCCT's own header code only (the headers of the OCCT
# found), with its reason.
configure_file(occt-ubsan-ignore.txt.in ${CMAKE_CURRENT_BINARY_DIR}/occt-ubsan-ignore.txt @ONLY)
set(TKML_FUZZ_SANITIZE -fsanitize=address,undefined -fno-sanitize=enum,float-cast-overflow
    -fno-sanitize-recover=all -fsanitize-ignorelist=${CMAKE_CURRENT_BINARY_DIR}/occt-ubsan-ignore.txt)
set(TKML_FUZZ_FLAGS ${TKMATHLITE_FP_FLAGS} -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link ${TKML_FUZZ_SANITIZE})

tkmathlite_clone_library(tkml_fuzz_clone_lib OPTIONS ${TKML_FUZZ_FLAGS})
tkmathlite_two_sided(tkml_fuzz_cases SIDE_MACRO CMP_SIDE SOURCES ${TKML_FUZZ_CASES} INCLUDES ${PROJECT_SOURCE_DIR}/compare
                     DEFINITIONS CMP_OCCT_VERSION_HEX=${TKMATHLITE_OCCT_VERSION_HEX} OPTIONS ${TKML_FUZZ_FLAGS}
                     NO_USER_FLAGS)

add_executable(tkml_fuzz Fuzz_Target.cxx ${PROJECT_SOURCE_DIR}/compare/harness/Compare_Registry.cxx
  $<TARGET_OBJECTS:tkml_fuzz_cases_occt> $<TARGET_OBJECTS:tkml_fuzz_cases_clone>)
target_include_directories(tkml_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/compare ${PROJECT_SOURCE_DIR}/src)
target_compile_options(tkml_fuzz PRIVATE ${TKML_FUZZ_FLAGS})
target_link_options(tkml_fuzz PRIVATE -fsanitize=fuzzer ${TKML_FUZZ_SANITIZE})
target_link_libraries(tkml_fuzz PRIVATE TKMath TKernel tkml_fuzz_clone_lib)
