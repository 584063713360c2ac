cmake_minimum_required(VERSION 3.16)
project(TKMathLite VERSION 0.1.0 DESCRIPTION "OCCT 7.6.3 gp rotation math, bit for bit, without OCCT" LANGUAGES CXX)

option(TKMATHLITE_BUILD_TESTS "Build the unit tests (GoogleTest)" ON)
option(TKMATHLITE_BUILD_COMPARE "Build the comparison suite when OpenCASCADE is found" ON)
option(TKMATHLITE_REQUIRE_COMPARE "Fail the configuration when the comparison suite cannot be built" OFF)
option(TKMATHLITE_BUILD_FUZZ "Build the libFuzzer targets fuzz/compare (with OCCT) and fuzz/gprot (needs clang++)" OFF)
option(TKMATHLITE_BUILD_BENCH "Build the benchmarks against OpenCASCADE when Google Benchmark is found" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# Bits depend on every product and sum being rounded on its own, as in Debian's OCCT build:
# no fused multiply-add, whatever the target machine offers.
set(TKMATHLITE_FP_FLAGS -ffp-contract=off)

# Speed that leaves every result bit alone (the comparison suite checks): -O3 outside Debug builds, and
# link-time optimisation, so that a user binary built with -flto inlines our out-of-line members.
# Never -ffast-math; -ffp-contract=off stays. Not -fno-math-errno either: it gives the same values, but
# GCC will not inline a function built with it into user code built without it, which costs more.
option(TKMATHLITE_LTO "Build TKMathLite with link-time optimisation (fat objects)" ON)
set(TKMATHLITE_SPEED_FLAGS $<$<NOT:$<CONFIG:Debug>>:-O3>)

# ASan + UBSan for every target of the project (library, namespaced clone, unit tests, comparison suite):
# the first report ends the program, so a run with no report is a clean run. OCCT's libraries stay as shipped.
option(TKMATHLITE_SANITIZE "Build every target with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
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
if(TKMATHLITE_LTO)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT TKMATHLITE_LTO_SUPPORTED LANGUAGES CXX)
endif()
# How the library's sources are compiled, in one place: the shipped target and every second build of the same
# sources (the namespaced clone of the comparison suite) call this, so the suite checks the bits we ship.
# The library's own view of the headers (TKMATHLITE_CHECKED_INLINE in Standard_Macro.hxx), for every build of
# its sources, the fuzz target's (other compiler and options) included.
set(TKMATHLITE_LIBRARY_DEFINITIONS TKMATHLITE_BUILDING_LIBRARY)
function(tkmathlite_library_build_settings theTarget)
  target_compile_options(${theTarget} PRIVATE ${TKMATHLITE_FP_FLAGS} ${TKMATHLITE_SPEED_FLAGS} -Wall -Wextra)
  target_compile_definitions(${theTarget} PRIVATE ${TKMATHLITE_LIBRARY_DEFINITIONS})
  if(TKMATHLITE_LTO_SUPPORTED)
    # Fat objects: a user link without -flto still finds ordinary machine code in the archive.
    set_target_properties(${theTarget} PROPERTIES INTERPROCEDURAL_OPTIMIZATION ON)
    target_compile_options(${theTarget} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-ffat-lto-objects>)
  endif()
endfunction()
tkmathlite_library_build_settings(TKMathLite)
include(cmake/TKMathLiteTwoSided.cmake)
set_target_properties(TKMathLite PROPERTIES OUTPUT_NAME TKMathLite)
include(cmake/TKMathLiteInstall.cmake)

include(CTest)

if(TKMATHLITE_BUILD_TESTS AND BUILD_TESTING)
  add_subdirectory(test)
  add_subdirectory(examples)
endif()

if(TKMATHLITE_BUILD_COMPARE)
  find_package(OpenCASCADE CONFIG QUIET)
  if(OpenCASCADE_FOUND)
    message(STATUS "TKMath-lite: comparison suite against OpenCASCADE ${OpenCASCADE_VERSION}")
    add_subdirectory(compare)
    if(TKMATHLITE_BUILD_FUZZ)
      add_subdirectory(fuzz/compare)
    endif()
    if(TKMATHLITE_BUILD_BENCH)
      add_subdirectory(bench)
    endif()
  elseif(TKMATHLITE_REQUIRE_COMPARE)
    message(FATAL_ERROR "TKMATHLITE_REQUIRE_COMPARE is set but OpenCASCADE was not found (apt-get install libocct-foundation-dev)")
  else()
    message(STATUS "TKMath-lite: OpenCASCADE not found, comparison suite skipped")
  endif()
endif()

add_subdirectory(gprot)
if(TKMATHLITE_BUILD_FUZZ AND TKMATHLITE_BUILD_GPROT)
  add_subdirectory(fuzz/gprot)
endif()
