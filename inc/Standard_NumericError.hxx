// TKMath-lite: Standard_NumericError, raised when a numeric operation has no defined result.
#ifndef TKMathLite_Standard_NumericError_hxx
#define TKMathLite_Standard_NumericError_hxx

#include "Standard_DefineException.hxx"
#include "Standard_SStream.hxx"
#include "Standard_Failure.hxx"

//! Throws Standard_NumericError when CONDITION holds, unless No_Exception or No_Standard_NumericError is defined.
#if defined(No_Exception) || defined(No_Standard_NumericError)
#define Standard_NumericError_Raise_if(CONDITION, MESSAGE)
#else
#define Standard_NumericError_Raise_if(CONDITION, MESSAGE)                                                             \
  if (CONDITION)                                                                                                       \
    throw Standard_NumericError(MESSAGE);
#endif

TKMATHLITE_NS_BEGIN
DEFINE_STANDARD_EXCEPTION(Standard_NumericError, Standard_Failure)
TKMATHLITE_NS_END

#endif
