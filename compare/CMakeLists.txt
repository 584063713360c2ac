# The comparison suite: every public member of the clone against the real OpenCASCADE, in one process.
#
# Each compare/<Class>_compare.cxx is compiled twice from the same text: once against OCCT's headers
# (side "occt") and once against inc/ with the clone moved into namespace tkml (side "clone"). The clone's
# sources are compiled a second time into that namespace too, so no symbol is defined twice and no inline
# function of one library can silently replace the other's.
include(GoogleTest)

# TKMATHLITE_COMPARE_USER_DEFINES (e.g. No_Exception or No_Standard_OutOfRange) is defined for the user-side code
# only (the case objects of both sides): OCCT's header-inline checks and the clone's disappear alike, the libraries
# stay as built.
file(GLOB TKML_CMP_CASES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_compare.cxx)
tkmathlite_use_comma_locale(Standard_CString_compare.cxx Standard_Character_compare.cxx)

# The clone, namespaced, for this suite only, compiled exactly as the shipped TKMathLite (same options, same
# link-time optimisation): the bits checked here are the bits users get and the benchmarks time.
tkmathlite_clone_library(tkml_cmp_clone_lib SHIPPED)

# Side-neutral harness: registry, comparison of records, input draws.
add_library(tkml_cmp_core OBJECT harness/Compare_Registry.cxx)
target_include_directories(tkml_cmp_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)

# The cases, against OCCT (tkml_cmp_occt) and against the clone (tkml_cmp_clone), compiled as user code.
# CMP_OCCT_VERSION_HEX, on both sides, lets a case that does not compile against some OCCT be left out alike.
tkmathlite_two_sided(tkml_cmp SIDE_MACRO CMP_SIDE SOURCES ${TKML_CMP_CASES} INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}
                     DEFINITIONS CMP_OCCT_VERSION_HEX=${TKMATHLITE_OCCT_VERSION_HEX} ${TKMATHLITE_COMPARE_USER_DEFINES})

# The description of that OCCT for the report's header (version, headers, loaded library, build type, whether its
# compiled members raise), compiled against OCCT only.
add_library(tkml_cmp_reference OBJECT harness/Compare_Reference.cxx)
target_include_directories(tkml_cmp_reference PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(tkml_cmp_reference SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_compile_definitions(tkml_cmp_reference PRIVATE CMP_OCCT_INCLUDE_DIR="${OpenCASCADE_INCLUDE_DIR}"
                           CMP_OCCT_BUILD_TYPE="${OpenCASCADE_BUILD_TYPE}")
target_compile_options(tkml_cmp_reference PRIVATE -Wno-deprecated-declarations)

# The list of public members in scope, read from our headers: the coverage check needs one case per member.
set(TKML_MEMBERS_FILE ${CMAKE_CURRENT_BINARY_DIR}/members.txt)
add_custom_command(OUTPUT ${TKML_MEMBERS_FILE}
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/members.py --all ${PROJECT_SOURCE_DIR}/inc > ${TKML_MEMBERS_FILE}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/members.py ${TKMATHLITE_HEADERS}
  COMMENT "Listing the public members in scope")
add_custom_target(tkml_cmp_members ALL DEPENDS ${TKML_MEMBERS_FILE})

set(TKML_CMP_LIBS GTest::gtest TKMath TKernel tkml_cmp_clone_lib)

add_executable(tkml_compare_tests harness/Compare_GTest.cxx
  $<TARGET_OBJECTS:tkml_cmp_core> $<TARGET_OBJECTS:tkml_cmp_occt> $<TARGET_OBJECTS:tkml_cmp_clone>)
target_include_directories(tkml_compare_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(tkml_compare_tests PRIVATE TKML_MEMBERS_FILE="${TKML_MEMBERS_FILE}")
target_link_libraries(tkml_compare_tests PRIVATE ${TKML_CMP_LIBS})
add_dependencies(tkml_compare_tests tkml_cmp_members)
gtest_discover_tests(tkml_compare_tests TEST_PREFIX "compare." DISCOVERY_TIMEOUT 120)

# The report: its main, formats and the bad-input table, one object library for the report and its self-test twin.
list(JOIN TKMATHLITE_COMPARE_USER_DEFINES " " TKML_USER_DEFINES_TEXT)
add_library(tkml_cmp_report_main OBJECT harness/Compare_Report.cxx harness/Compare_ReportFormats.cxx
  harness/Compare_BadInputs.cxx)
target_include_directories(tkml_cmp_report_main PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(tkml_cmp_report_main PRIVATE TKML_MEMBERS_FILE="${TKML_MEMBERS_FILE}"
                           TKML_USER_DEFINES_TEXT="${TKML_USER_DEFINES_TEXT}")
add_dependencies(tkml_cmp_report_main tkml_cmp_members)

set(TKML_CMP_REPORT_OBJECTS $<TARGET_OBJECTS:tkml_cmp_report_main> $<TARGET_OBJECTS:tkml_cmp_core>
    $<TARGET_OBJECTS:tkml_cmp_reference> $<TARGET_OBJECTS:tkml_cmp_occt> $<TARGET_OBJECTS:tkml_cmp_clone>)
add_executable(tkml_compare_report ${TKML_CMP_REPORT_OBJECTS})
target_link_libraries(tkml_compare_report PRIVATE ${TKML_CMP_LIBS})
# Against another OCCT than the 7.6.3 the clone reproduces, differences are the report's data, not failures.
if(OpenCASCADE_VERSION VERSION_EQUAL 7.6.3)
  add_test(NAME compare.report COMMAND tkml_compare_report --no-progress)
else()
  message(STATUS "TKMath-lite: OCCT ${OpenCASCADE_VERSION} is not 7.6.3: compare.report runs with --expect-differences")
  add_test(NAME compare.report COMMAND tkml_compare_report --no-progress --expect-differences)
endif()

# The report's self-test: the same report linked with a clone whose gp_Dir::AngleWithRef has the last bit of one
# result flipped (TKMATHLITE_COMPARE_ALTERED_MEMBER, seen by this one object only). It comes before the clone's
# archive on the link line and defines every symbol the archive's gp_Dir object would, so that object is never
# pulled in. The tests below check that the report finds, names and reproduces the difference, and that
# --expect-differences turns it into data. Costs one source file and one link.
add_library(tkml_cmp_altered_member OBJECT ${PROJECT_SOURCE_DIR}/src/gp_Dir.cxx)
target_include_directories(tkml_cmp_altered_member PRIVATE ${PROJECT_SOURCE_DIR}/inc ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(tkml_cmp_altered_member PRIVATE TKMATHLITE_NAMESPACE=${TKMATHLITE_CLONE_NAMESPACE}
                           TKMATHLITE_COMPARE_ALTERED_MEMBER)
tkmathlite_library_build_settings(tkml_cmp_altered_member)
add_executable(tkml_compare_report_altered ${TKML_CMP_REPORT_OBJECTS} $<TARGET_OBJECTS:tkml_cmp_altered_member>)
target_link_libraries(tkml_compare_report_altered PRIVATE ${TKML_CMP_LIBS})

# The report's options, formats and documentation (compare/tools/report_tests.py): usage errors, filters, rounds,
# seed, JSON, JUnit, --repro, the progress line on a terminal, the man page against --help; and the self-test above.
set(TKML_REPORT_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/report_tests.py)
foreach(aGroup options formats repro progress docs altered)
  add_test(NAME compare.report_${aGroup}
    COMMAND ${Python3_EXECUTABLE} ${TKML_REPORT_TESTS} ${aGroup} $<TARGET_FILE:tkml_compare_report>
            $<TARGET_FILE:tkml_compare_report_altered> ${CMAKE_CURRENT_SOURCE_DIR}/tkml_compare_report.1
            ${CMAKE_CURRENT_BINARY_DIR}/report_tests)
endforeach()

# With link-time optimisation, the cases and the two programs are linked with -flto as a user of the library
# would (and as the benchmarks are): the clone's members are then inlined into the calling code, and the suite
# checks the bits of that code too. The fat objects of the library keep the plain link tested by the examples.
# The same with user-side defines (No_Exception, ...): the cases' unchecked copies of the header-inline members
# then share their symbols with the checked ones the library was compiled with, and the report shows that the
# library's members keep their own (TKMATHLITE_CHECKED_INLINE, docs/robustness.md).
if(TKMATHLITE_USER_LTO)
  set_target_properties(tkml_cmp_core tkml_cmp_reference tkml_cmp_report_main tkml_compare_tests tkml_compare_report
                        tkml_compare_report_altered PROPERTIES INTERPROCEDURAL_OPTIMIZATION ON)
endif()

# The bad-input table docs/bad-inputs.md is generated from the suite: `cmake --build <dir> --target
# tkml_bad_inputs_doc` rewrites it; the test fails while the committed table differs from a fresh one. Only in the
# default build against OCCT 7.6.3: with user-side defines (No_Exception, ...) or another OCCT the outcomes are
# meant to differ.
set(TKML_BAD_INPUTS_DOC ${PROJECT_SOURCE_DIR}/docs/bad-inputs.md)
add_custom_target(tkml_bad_inputs_doc
  COMMAND tkml_compare_report --bad-inputs ${TKML_BAD_INPUTS_DOC}
  DEPENDS tkml_compare_report
  COMMENT "Regenerating docs/bad-inputs.md from the comparison suite")
if(TKMATHLITE_COMPARE_USER_DEFINES STREQUAL "" AND OpenCASCADE_VERSION VERSION_EQUAL 7.6.3)
  add_test(NAME compare.bad_inputs_doc_current
    COMMAND sh -c "\"$1\" --bad-inputs \"$2\" >/dev/null && diff -u \"$3\" \"$2\" | head -40 && cmp -s \"$3\" \"$2\" || { echo \"docs/bad-inputs.md is out of date: cmake --build <build dir> --target tkml_bad_inputs_doc\"; exit 1; }"
            sh $<TARGET_FILE:tkml_compare_report> ${CMAKE_CURRENT_BINARY_DIR}/bad-inputs.md ${TKML_BAD_INPUTS_DOC})
endif()

# The usage examples, built a second time against the real OCCT: same source, same output.
file(GLOB TKML_EXAMPLES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.cxx)
foreach(aSource ${TKML_EXAMPLES})
  get_filename_component(aName ${aSource} NAME_WE)
  add_executable(example_${aName}_occt ${aSource})
  target_include_directories(example_${aName}_occt PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_compile_options(example_${aName}_occt PRIVATE ${TKMATHLITE_FP_FLAGS} -Wno-deprecated-declarations)
  target_link_libraries(example_${aName}_occt PRIVATE TKMath TKernel)
  if(TARGET example_${aName})
    add_test(NAME compare.example_${aName}_same_output
      COMMAND ${CMAKE_COMMAND} -DFIRST=$<TARGET_FILE:example_${aName}_occt> -DSECOND=$<TARGET_FILE:example_${aName}>
              -P ${PROJECT_SOURCE_DIR}/cmake/CompareOutputs.cmake)
  endif()
endforeach()

# The drop-in program of test/ (OCCT code that leans on what OCCT's headers bring along), built against the real
# OCCT: it must build there as it does against inc/, and print the same.
if(TARGET tkml_dropin_includes)
  add_executable(tkml_dropin_includes_occt ${PROJECT_SOURCE_DIR}/test/TKMathLite_DropInIncludes.cxx)
  set_target_properties(tkml_dropin_includes_occt PROPERTIES CXX_STANDARD 11 CXX_EXTENSIONS OFF)
  target_include_directories(tkml_dropin_includes_occt PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_compile_options(tkml_dropin_includes_occt PRIVATE ${TKMATHLITE_FP_FLAGS} -Wno-deprecated-declarations)
  target_link_libraries(tkml_dropin_includes_occt PRIVATE TKMath TKernel)
  add_test(NAME compare.dropin_includes_same_output
    COMMAND ${CMAKE_COMMAND} -DFIRST=$<TARGET_FILE:tkml_dropin_includes_occt> -DSECOND=$<TARGET_FILE:tkml_dropin_includes>
            -P ${PROJECT_SOURCE_DIR}/cmake/CompareOutputs.cmake)
endif()

# After the same #include, the same headers as with OCCT: every OCCT header this library provides and every
# standard header (compare/tools/same_includes.py).
add_test(NAME compare.same_includes_as_occt
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/compare/tools/same_includes.py ${CMAKE_CXX_COMPILER}
          ${PROJECT_SOURCE_DIR}/inc ${OpenCASCADE_INCLUDE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/same_includes)

# The same API and the same inline/out-of-line split as OCCT: every header declares the members OCCT's header of
# the same name declares, and our archive defines out of line exactly the functions OCCT's libraries export
# (compare/tools/same_api.py, same_split.py; the known omissions, each with its reason, in not_provided.txt).
add_test(NAME compare.same_api_as_occt
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/same_api.py ${PROJECT_SOURCE_DIR}/inc
          ${OpenCASCADE_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/tools/not_provided.txt)
add_test(NAME compare.same_split_as_occt
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/same_split.py ${CMAKE_NM} $<TARGET_FILE:TKMathLite>
          ${OpenCASCADE_INCLUDE_DIR} ${PROJECT_SOURCE_DIR}/inc ${CMAKE_CURRENT_SOURCE_DIR}/tools/not_provided.txt
          $<TARGET_FILE:TKMath> $<TARGET_FILE:TKernel>)
