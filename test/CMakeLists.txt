find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB TKMATHLITE_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cxx)
# NoException_<Class>_test.cxx are built apart (below), each with the range checks compiled out.
list(FILTER TKMATHLITE_UNIT_TESTS EXCLUDE REGEX "/NoException_[^/]*_test\\.cxx$")
add_executable(tkml_unit_tests ${TKMATHLITE_UNIT_TESTS})
tkmathlite_use_comma_locale(Standard_CString_test.cxx Standard_Character_test.cxx)
target_include_directories(tkml_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_compile_options(tkml_unit_tests PRIVATE ${TKMATHLITE_FP_FLAGS})
target_link_libraries(tkml_unit_tests PRIVATE TKMathLite::TKMathLite GTest::gtest GTest::gtest_main)
gtest_discover_tests(tkml_unit_tests TEST_PREFIX "unit." DISCOVERY_TIMEOUT 60)

# The index accessors with No_Exception, and the library's compiled members keeping their checks: each file its
# own executable, so that the unchecked inline functions never meet the unit tests that expect the checks; the
# sanitize build runs them under ASan.
file(GLOB TKMATHLITE_NOEXCEPTION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/NoException_*_test.cxx)
foreach(aSource ${TKMATHLITE_NOEXCEPTION_TESTS})
  get_filename_component(aName ${aSource} NAME_WE)
  add_executable(tkml_${aName} ${aSource})
  target_compile_definitions(tkml_${aName} PRIVATE No_Exception)
  target_compile_options(tkml_${aName} PRIVATE ${TKMATHLITE_FP_FLAGS})
  target_link_libraries(tkml_${aName} PRIVATE TKMathLite::TKMathLite GTest::gtest GTest::gtest_main)
  # Linked as a user with -flto would: one body per inline member for the whole program.
  set_target_properties(tkml_${aName} PROPERTIES INTERPROCEDURAL_OPTIMIZATION ON)
  gtest_discover_tests(tkml_${aName} TEST_PREFIX "noexception." DISCOVERY_TIMEOUT 60)
endforeach()

# No library source calls a header-inline member that can throw out of line (TKMATHLITE_CHECKED_INLINE in
# Standard_Macro.hxx): it compiles the sources at -O0 and reads the calls left in the objects (x86-64; with clang,
# GCC finds the members that can throw).
find_package(Python3 COMPONENTS Interpreter)
find_program(TKMATHLITE_GXX NAMES g++)
if(Python3_Interpreter_FOUND AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64"
   AND (CMAKE_CXX_COMPILER_ID STREQUAL "GNU" OR (CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND TKMATHLITE_GXX)))
  set(aScanCompiler ${CMAKE_CXX_COMPILER})
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(aScanCompiler ${TKMATHLITE_GXX})
  endif()
  add_test(NAME headers.checked_inline_marked
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/TKMathLite_CheckedInline_test.py
            ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/checked_inline ${aScanCompiler})
endif()

# The public headers must stay usable from C++11 code, as OCCT 7.6.3's are.
file(GLOB TKMATHLITE_PUBLIC_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/inc/*.hxx)
set(TKMATHLITE_CXX11_TU ${CMAKE_CURRENT_BINARY_DIR}/all_headers_cxx11.cxx)
set(TKMATHLITE_CXX11_TEXT "// Generated: includes every public header once.\n")
foreach(aHeader ${TKMATHLITE_PUBLIC_HEADERS})
  get_filename_component(aName ${aHeader} NAME)
  string(APPEND TKMATHLITE_CXX11_TEXT "#include <${aName}>\n")
endforeach()
string(APPEND TKMATHLITE_CXX11_TEXT "int main() { return 0; }\n")
file(GENERATE OUTPUT ${TKMATHLITE_CXX11_TU} CONTENT "${TKMATHLITE_CXX11_TEXT}")
add_executable(tkml_headers_cxx11 ${TKMATHLITE_CXX11_TU})
set_target_properties(tkml_headers_cxx11 PROPERTIES CXX_STANDARD 11 CXX_EXTENSIONS OFF)
target_link_libraries(tkml_headers_cxx11 PRIVATE TKMathLite::TKMathLite)
add_test(NAME headers.compile_as_cxx11 COMMAND tkml_headers_cxx11)

# What the headers take from the standard library. By default they make visible what OCCT's make visible: an
# OCCT-style program that uses std::cout, std::sqrt, M_PI, ... after including only gp headers builds with no
# define, as C++11 (compare/ builds it against OCCT too and requires the same output). With
# TKMATHLITE_LIGHT_HEADERS, the gp headers include only <iosfwd> and C headers.
add_executable(tkml_dropin_includes TKMathLite_DropInIncludes.cxx)
set_target_properties(tkml_dropin_includes PROPERTIES CXX_STANDARD 11 CXX_EXTENSIONS OFF)
target_compile_options(tkml_dropin_includes PRIVATE ${TKMATHLITE_FP_FLAGS})
target_link_libraries(tkml_dropin_includes PRIVATE TKMathLite::TKMathLite)
add_test(NAME headers.dropin_includes COMMAND tkml_dropin_includes)
add_executable(tkml_light_headers TKMathLite_LightHeaders.cxx)
target_compile_definitions(tkml_light_headers PRIVATE TKMATHLITE_LIGHT_HEADERS)
target_compile_options(tkml_light_headers PRIVATE ${TKMATHLITE_FP_FLAGS})
target_link_libraries(tkml_light_headers PRIVATE TKMathLite::TKMathLite)
add_test(NAME headers.light_headers COMMAND tkml_light_headers)

# Members called from several threads on shared const inputs give the single-thread results; the ThreadSanitizer
# step of CI builds this program with -fsanitize=thread and runs it with 0 reports.
find_package(Threads REQUIRED)
add_executable(tkml_threads TKMathLite_Threads.cxx)
target_link_libraries(tkml_threads PRIVATE TKMathLite::TKMathLite Threads::Threads)
add_test(NAME threads.shared_const_inputs COMMAND tkml_threads)
