// TKMath-lite: Standard_RangeError, raised when a value lies outside its permitted range.
#ifndef TKMathLite_Standard_RangeError_hxx
#define TKMathLite_Standard_RangeError_hxx

#include "Standard_DefineException.hxx"
#include "Standard_SStream.hxx"
#include "Standard_DomainError.hxx"

//! Throws Standard_RangeError when CONDITION holds, unless No_Exception or No_Standard_RangeError is defined.
#if defined(No_Exception) || defined(No_Standard_RangeError)
#define Standard_RangeError_Raise_if(CONDITION, MESSAGE)
#else
#define Standard_RangeError_Raise_if(CONDITION, MESSAGE)                                                               \
  if (CONDITION)                                                                                                       \
    throw Standard_RangeError(MESSAGE);
#endif

TKMATHLITE_NS_BEGIN
DEFINE_STANDARD_EXCEPTION(Standard_RangeError, Standard_DomainError)
TKMATHLITE_NS_END

#endif
