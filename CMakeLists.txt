cmake_minimum_required(VERSION 3.18)
project(TKMathLite VERSION 0.1.0 DESCRIPTION "OCCT 7.6.3 gp rotation math, bit for bit, without OCCT" LANGUAGES CXX)

# ---- Options (cmake -D<NAME>=<value>); everything else follows from them ----------------------------------------
# What is built besides the library.
option(TKMATHLITE_BUILD_TESTS "Unit tests, header checks and examples (needs GoogleTest)" ON)
set(TKMATHLITE_COMPARE AUTO CACHE STRING
    "Comparison suite against the real OCCT: AUTO (when OpenCASCADE and GoogleTest are found), ON (required), OFF")
set_property(CACHE TKMATHLITE_COMPARE PROPERTY STRINGS AUTO ON OFF)
option(TKMATHLITE_BUILD_BENCH "Benchmarks against OCCT, with the comparison suite, when Google Benchmark is found" ON)
option(TKMATHLITE_BUILD_FUZZ "libFuzzer targets: fuzz/compare (needs OCCT) and fuzz/gprot (needs clang++)" OFF)
# How the library is built.
option(TKMATHLITE_LTO "Ship link-time-optimisation objects: off, as a user's -flto would otherwise inline our compiled members and, on FMA targets, contract them" OFF)
option(TKMATHLITE_SANITIZE "Every target with AddressSanitizer and UndefinedBehaviorSanitizer (for the test suite)" OFF)
# How the user-side code of the two-sided programs (comparison cases, benchmark bodies) is built: as a user's code,
# with the build type's flags only, unless these say otherwise (the build matrix, the No_* builds).
set(TKMATHLITE_USER_FLAGS "" CACHE STRING "Compile options (a list) of the user-side code of the two-sided programs")
option(TKMATHLITE_USER_LTO "Link the user-side code of the two-sided programs with -flto" OFF)
set(TKMATHLITE_USER_CXX_STANDARD "" CACHE STRING "C++ standard of the user-side code of the two-sided programs (default: 17)")
set(TKMATHLITE_COMPARE_USER_DEFINES "" CACHE STRING
    "Definitions (a list) for the comparison cases of both sides, e.g. No_Exception")
# Install rules: on when this is the top-level project; pulled in with add_subdirectory(), the parent decides.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(aTopLevel ON)
else()
  set(aTopLevel OFF)
endif()
option(TKMATHLITE_INSTALL "Generate the install rules (headers, library, CMake package, pkg-config file, gprot)" ${aTopLevel})
# ---------------------------------------------------------------------------------------------------------------------

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# Warnings on every target of the project.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra)
endif()

# Bits depend on every product and sum being rounded on its own, as in Debian's OCCT build:
# no fused multiply-add in the library's compiled code, whatever the target machine offers.
set(TKMATHLITE_FP_FLAGS -ffp-contract=off)

# Speed that leaves every result bit alone (the comparison suite checks): -O3 outside Debug builds.
# Never -ffast-math; -ffp-contract=off stays. Not -fno-math-errno either: it gives the same values, but
# GCC will not inline a function built with it into user code built without it, which costs more.
set(TKMATHLITE_SPEED_FLAGS $<$<NOT:$<CONFIG:Debug>>:-O3>)

# ASan + UBSan for every target of the project (library, namespaced clone, unit tests, comparison suite):
# the first report ends the program, so a run with no report is a clean run. OCCT's libraries stay as shipped.
if(TKMATHLITE_SANITIZE)
  # Not the enum check: a gp_TrsfForm outside the enumerators is part of OCCT's API surface (SetForm takes
  # any value, InitFromJson stores whatever integer the text holds), so OCCT's own inline Form() would be
  # reported for inputs the comparison feeds it on purpose.
  set(TKMATHLITE_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize=enum -fno-sanitize-recover=all
      -fno-omit-frame-pointer)
  add_compile_options(${TKMATHLITE_SANITIZE_FLAGS})
  add_link_options(-fsanitize=address,undefined)
endif()

file(GLOB TKMATHLITE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cxx)
file(GLOB TKMATHLITE_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/inc/*.hxx ${CMAKE_CURRENT_SOURCE_DIR}/inc/*.h)

add_library(TKMathLite STATIC ${TKMATHLITE_SOURCES})
add_library(TKMathLite::TKMathLite ALIAS TKMathLite)
target_include_directories(TKMathLite
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/inc> $<INSTALL_INTERFACE:include/tkmathlite>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
if(TKMATHLITE_LTO AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # clang's LTO objects hold bitcode only: an archive of them would link only with -flto.
  message(WARNING "TKMATHLITE_LTO needs fat LTO objects, which clang does not make: the archive is built without LTO")
elseif(TKMATHLITE_LTO)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT TKMATHLITE_LTO_SUPPORTED LANGUAGES CXX)
endif()
if(TKMATHLITE_USER_LTO)
  include(CheckIPOSupported)
  check_ipo_supported(LANGUAGES CXX)
endif()
# How the library's sources are compiled, in one place: the shipped target and every second build of the same
# sources (the namespaced clone of the comparison suite) call this, so the suite checks the bits we ship.
# The library's own view of the headers (TKMATHLITE_CHECKED_INLINE in Standard_Macro.hxx), for every build of
# its sources, the fuzz target's (other compiler and options) included.
set(TKMATHLITE_LIBRARY_DEFINITIONS TKMATHLITE_BUILDING_LIBRARY)
# Sources compiled without SLP vectorisation: their members chain products through the object's own entries,
# and the vectoriser's 16-byte loads of entries just written one by one wait for those stores to retire
# (src/TKMathLite_Forwarding.hxx). Same values either way; measured faster with GCC 12 and clang 14.
set(TKMATHLITE_SCALAR_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/gp_Trsf.cxx)
set(TKMATHLITE_NO_SLP_FLAGS $<$<CXX_COMPILER_ID:GNU>:-fno-tree-slp-vectorize> $<$<CXX_COMPILER_ID:Clang>:-fno-slp-vectorize>)
function(tkmathlite_library_build_settings theTarget)
  target_compile_options(${theTarget} PRIVATE ${TKMATHLITE_FP_FLAGS} ${TKMATHLITE_SPEED_FLAGS})
  set_property(SOURCE ${TKMATHLITE_SCALAR_SOURCES} TARGET_DIRECTORY ${theTarget} APPEND PROPERTY COMPILE_OPTIONS
               ${TKMATHLITE_NO_SLP_FLAGS})
  target_compile_definitions(${theTarget} PRIVATE ${TKMATHLITE_LIBRARY_DEFINITIONS})
  if(TKMATHLITE_LTO_SUPPORTED)
    # Fat objects with GCC: a user link without -flto still finds ordinary machine code in the archive (clang's
    # LTO objects are bitcode only: such an archive links only with -flto).
    set_target_properties(${theTarget} PROPERTIES INTERPROCEDURAL_OPTIMIZATION ON)
    target_compile_options(${theTarget} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-ffat-lto-objects>)
  endif()
endfunction()
tkmathlite_library_build_settings(TKMathLite)
include(cmake/TKMathLiteTwoSided.cmake)
set_target_properties(TKMathLite PROPERTIES OUTPUT_NAME TKMathLite)
include(cmake/TKMathLiteInstall.cmake)

include(CTest)
include(cmake/CommaLocale.cmake) # a ',' decimal locale for the C-locale printing tests, found when first used

if(TKMATHLITE_BUILD_TESTS AND BUILD_TESTING)
  add_subdirectory(test)
  add_subdirectory(examples)
endif()

# The comparison suite needs the real OCCT, GoogleTest and Python; AUTO builds it when all three are there.
# The reference is whichever OCCT OpenCASCADE_DIR points to (Debian's by default). Its package adds OCCT's own
# compile definitions to the directory that finds it (for an OCCT built without exceptions, No_Exception in its
# build type): they are put back as they were, so that the library and the suite are built as they always are.
set(TKMATHLITE_BUILD_COMPARE OFF)
if(NOT TKMATHLITE_COMPARE STREQUAL "OFF")
  get_directory_property(aDefinitionsBeforeOcct COMPILE_DEFINITIONS)
  find_package(OpenCASCADE CONFIG QUIET)
  set_directory_properties(PROPERTIES COMPILE_DEFINITIONS "${aDefinitionsBeforeOcct}")
  find_package(GTest QUIET)
  find_package(Python3 QUIET COMPONENTS Interpreter)
  if(OpenCASCADE_FOUND AND GTest_FOUND AND Python3_Interpreter_FOUND)
    set(TKMATHLITE_BUILD_COMPARE ON)
  elseif(TKMATHLITE_COMPARE STREQUAL "ON")
    message(FATAL_ERROR "TKMATHLITE_COMPARE=ON needs OpenCASCADE (found: ${OpenCASCADE_FOUND}), GoogleTest "
                        "(${GTest_FOUND}) and Python 3 (${Python3_Interpreter_FOUND}): "
                        "apt-get install libocct-foundation-dev libtbb-dev libgtest-dev python3")
  else()
    message(STATUS "TKMath-lite: comparison suite skipped (OpenCASCADE ${OpenCASCADE_FOUND}, GoogleTest "
                   "${GTest_FOUND}, Python 3 ${Python3_Interpreter_FOUND})")
  endif()
endif()
if(TKMATHLITE_BUILD_COMPARE)
  message(STATUS "TKMath-lite: comparison suite against OpenCASCADE ${OpenCASCADE_VERSION} (${OpenCASCADE_DIR})")
  # OCC_VERSION_HEX of that OCCT, for the cases of both sides (CMP_OCCT_VERSION_HEX).
  math(EXPR TKMATHLITE_OCCT_VERSION_HEX
       "(${OpenCASCADE_MAJOR_VERSION} << 16) | (${OpenCASCADE_MINOR_VERSION} << 8) | ${OpenCASCADE_MAINTENANCE_VERSION}"
       OUTPUT_FORMAT HEXADECIMAL)
  add_subdirectory(compare)
  if(TKMATHLITE_BUILD_FUZZ)
    add_subdirectory(fuzz/compare)
  endif()
  if(TKMATHLITE_BUILD_BENCH)
    add_subdirectory(bench)
  endif()
endif()

add_subdirectory(gprot)
if(TKMATHLITE_BUILD_FUZZ AND TKMATHLITE_BUILD_GPROT)
  add_subdirectory(fuzz/gprot)
endif()
