// TKMath-lite: Standard_DomainError, raised when an argument lies outside the domain of a function.
#ifndef TKMathLite_Standard_DomainError_hxx
#define TKMathLite_Standard_DomainError_hxx

#include "Standard_DefineException.hxx"
#include "Standard_SStream.hxx"
#include "Standard_Failure.hxx"

//! Throws Standard_DomainError when CONDITION holds, unless No_Exception or No_Standard_DomainError is defined.
#if defined(No_Exception) || defined(No_Standard_DomainError)
#define Standard_DomainError_Raise_if(CONDITION, MESSAGE)
#else
#define Standard_DomainError_Raise_if(CONDITION, MESSAGE)                                                              \
  if (CONDITION)                                                                                                       \
    throw Standard_DomainError(MESSAGE);
#endif

TKMATHLITE_NS_BEGIN
DEFINE_STANDARD_EXCEPTION(Standard_DomainError, Standard_Failure)
TKMATHLITE_NS_END

#endif
