# Fails when a program needs a shared library beyond the C++ runtime, libm and libc: a program linked
# against libTKMathLite.a alone must not pull in OCCT, TBB or anything else.
# Usage: cmake -DPROGRAM=<exe> -P CheckNeeded.cmake
execute_process(COMMAND objdump -p ${PROGRAM} OUTPUT_VARIABLE aDump RESULT_VARIABLE aCode)
if(NOT aCode EQUAL 0)
  message(FATAL_ERROR "objdump failed on ${PROGRAM}")
endif()
string(REGEX MATCHALL "NEEDED +[^\n]+" aNeeded "${aDump}")
set(anAllowed "^NEEDED +(libstdc\\+\\+\\.so|libm\\.so|libgcc_s\\.so|libc\\.so|ld-linux)")
foreach(anEntry ${aNeeded})
  if(NOT anEntry MATCHES "${anAllowed}")
    message(FATAL_ERROR "${PROGRAM} needs a library beyond libstdc++/libm/libc: ${anEntry}")
  endif()
  message(STATUS "${anEntry}")
endforeach()
