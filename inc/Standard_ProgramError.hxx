// TKMath-lite: Standard_ProgramError, raised when a program reaches a state it should never reach.
#ifndef TKMathLite_Standard_ProgramError_hxx
#define TKMathLite_Standard_ProgramError_hxx

#include "Standard_DefineException.hxx"
#include "Standard_SStream.hxx"
#include "Standard_Failure.hxx"

//! Throws Standard_ProgramError when CONDITION holds, unless No_Exception or No_Standard_ProgramError is defined.
#if defined(No_Exception) || defined(No_Standard_ProgramError)
#define Standard_ProgramError_Raise_if(CONDITION, MESSAGE)
#else
#define Standard_ProgramError_Raise_if(CONDITION, MESSAGE)                                                             \
  if (CONDITION)                                                                                                       \
    throw Standard_ProgramError(MESSAGE);
#endif

TKMATHLITE_NS_BEGIN
DEFINE_STANDARD_EXCEPTION(Standard_ProgramError, Standard_Failure)
TKMATHLITE_NS_END

#endif
