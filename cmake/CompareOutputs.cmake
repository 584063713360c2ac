# Runs two programs and fails unless they print the same text: used to show that an example written
# against OCCT's API prints the same with OCCT and with TKMath-lite.
# Usage: cmake -DFIRST=<exe> -DSECOND=<exe> -P CompareOutputs.cmake
execute_process(COMMAND ${FIRST} OUTPUT_VARIABLE aFirst RESULT_VARIABLE aFirstCode)
execute_process(COMMAND ${SECOND} OUTPUT_VARIABLE aSecond RESULT_VARIABLE aSecondCode)
if(NOT aFirstCode EQUAL 0 OR NOT aSecondCode EQUAL 0)
  message(FATAL_ERROR "exit codes: ${FIRST} ${aFirstCode}, ${SECOND} ${aSecondCode}")
endif()
if(NOT aFirst STREQUAL aSecond)
  message(FATAL_ERROR "outputs differ\n--- ${FIRST}\n${aFirst}\n--- ${SECOND}\n${aSecond}")
endif()
message(STATUS "same output:\n${aFirst}")
