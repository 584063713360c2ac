cmake_minimum_required(VERSION 3.16)
project(TKMathLite VERSION 0.1.0 DESCRIPTION "OCCT 7.6.3 gp rotation math, bit for bit, without OCCT" LANGUAGES CXX)

option(TKMATHLITE_BUILD_TESTS "Build the unit tests (GoogleTest)" ON)
option(TKMATHLITE_BUILD_COMPARE "Build the comparison suite when OpenCASCADE is found" ON)
option(TKMATHLITE_REQUIRE_COMPARE "Fail the configuration when the comparison suite cannot be built" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# Bits depend on every product and sum being rounded on its own, as in Debian's OCCT build:
# no fused multiply-add, whatever the target machine offers.
set(TKMATHLITE_FP_FLAGS -ffp-contract=off)

file(GLOB TKMATHLITE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cxx)
file(GLOB TKMATHLITE_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/inc/*.hxx ${CMAKE_CURRENT_SOURCE_DIR}/inc/*.h)

add_library(TKMathLite STATIC ${TKMATHLITE_SOURCES})
add_library(TKMathLite::TKMathLite ALIAS TKMathLite)
target_include_directories(TKMathLite
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/inc> $<INSTALL_INTERFACE:include/tkmathlite>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(TKMathLite PRIVATE ${TKMATHLITE_FP_FLAGS} -Wall -Wextra)
set_target_properties(TKMathLite PROPERTIES OUTPUT_NAME TKMathLite)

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
  elseif(TKMATHLITE_REQUIRE_COMPARE)
    message(FATAL_ERROR "TKMATHLITE_REQUIRE_COMPARE is set but OpenCASCADE was not found (apt-get install libocct-foundation-dev)")
  else()
    message(STATUS "TKMath-lite: OpenCASCADE not found, comparison suite skipped")
  endif()
endif()
