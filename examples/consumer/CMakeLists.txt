# A project that uses OCCT's gp package (gp_Quaternion, gp_Trsf), built against Debian's OCCT or against
# an installed TKMath-lite. main.cxx is the same in every case: only the lines in the branches below differ.
#
#   cmake -S . -B build -DGP_BACKEND=OCCT                    # before: Debian's OCCT
#   cmake -S . -B build -DGP_BACKEND=TKMathLite              # after: TKMath-lite's CMake package
#   cmake -S . -B build -DGP_BACKEND=TKMathLiteOCCTNames     # after, changing the find_package line only
#
# An installed TKMath-lite outside the default paths is found with -DCMAKE_PREFIX_PATH=<prefix>.
cmake_minimum_required(VERSION 3.16)
project(ValvePlacement LANGUAGES CXX)

set(GP_BACKEND "OCCT" CACHE STRING "Library for the gp classes: OCCT, TKMathLite or TKMathLiteOCCTNames")
set_property(CACHE GP_BACKEND PROPERTY STRINGS OCCT TKMathLite TKMathLiteOCCTNames)

add_executable(valve_placement main.cxx)

if(GP_BACKEND STREQUAL "OCCT")
  # Before: the gp classes from OCCT's TKMath.
  find_package(OpenCASCADE REQUIRED)
  target_include_directories(valve_placement PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(valve_placement PRIVATE TKMath)

elseif(GP_BACKEND STREQUAL "TKMathLite")
  # After: TKMath-lite. The imported target carries the include directory.
  find_package(TKMathLite 0.1 CONFIG REQUIRED)
  target_link_libraries(valve_placement PRIVATE TKMathLite::TKMathLite)

elseif(GP_BACKEND STREQUAL "TKMathLiteOCCTNames")
  # After, as a one-line switch: only find_package changes; the component OCCTNames provides
  # OpenCASCADE_INCLUDE_DIR and the targets TKMath and TKernel, all meaning TKMath-lite.
  find_package(TKMathLite 0.1 CONFIG REQUIRED COMPONENTS OCCTNames)
  target_include_directories(valve_placement PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(valve_placement PRIVATE TKMath)

else()
  message(FATAL_ERROR "GP_BACKEND must be OCCT, TKMathLite or TKMathLiteOCCTNames, not '${GP_BACKEND}'")
endif()
