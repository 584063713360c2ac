// TKMath-lite: Standard_DimensionError, raised when an argument has the wrong size for the operation.
#ifndef TKMathLite_Standard_DimensionError_hxx
#define TKMathLite_Standard_DimensionError_hxx

#include "Standard_DefineException.hxx"
#include "Standard_SStream.hxx"
#include "Standard_DomainError.hxx"

//! Throws Standard_DimensionError when CONDITION holds, unless No_Exception or No_Standard_DimensionError is
//! defined.
#if defined(No_Exception) || defined(No_Standard_DimensionError)
#define Standard_DimensionError_Raise_if(CONDITION, MESSAGE)
#else
#define Standard_DimensionError_Raise_if(CONDITION, MESSAGE)                                                           \
  if (CONDITION)                                                                                                       \
    throw Standard_DimensionError(MESSAGE);
#endif

TKMATHLITE_NS_BEGIN
DEFINE_STANDARD_EXCEPTION(Standard_DimensionError, Standard_DomainError)
TKMATHLITE_NS_END

#endif
