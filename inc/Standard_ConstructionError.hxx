// TKMath-lite: Standard_ConstructionError, raised when an object cannot be built from the arguments given.
#ifndef TKMathLite_Standard_ConstructionError_hxx
#define TKMathLite_Standard_ConstructionError_hxx

#include "Standard_DefineException.hxx"
#include "Standard_SStream.hxx"
#include "Standard_DomainError.hxx"

//! Throws Standard_ConstructionError when CONDITION holds, unless No_Exception or No_Standard_ConstructionError is
//! defined.
#if defined(No_Exception) || defined(No_Standard_ConstructionError)
#define Standard_ConstructionError_Raise_if(CONDITION, MESSAGE)
#else
#define Standard_ConstructionError_Raise_if(CONDITION, MESSAGE)                                                        \
  if (CONDITION)                                                                                                       \
    throw Standard_ConstructionError(MESSAGE);
#endif

TKMATHLITE_NS_BEGIN
DEFINE_STANDARD_EXCEPTION(Standard_ConstructionError, Standard_DomainError)
TKMATHLITE_NS_END

#endif
