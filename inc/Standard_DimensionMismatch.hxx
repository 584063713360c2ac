// TKMath-lite: Standard_DimensionMismatch, raised when two operands that must have the same size do not.
#ifndef TKMathLite_Standard_DimensionMismatch_hxx
#define TKMathLite_Standard_DimensionMismatch_hxx

#include "Standard_DefineException.hxx"
#include "Standard_SStream.hxx"
#include "Standard_DimensionError.hxx"

//! Throws Standard_DimensionMismatch when CONDITION holds, unless No_Exception or No_Standard_DimensionMismatch
//! is defined.
#if defined(No_Exception) || defined(No_Standard_DimensionMismatch)
#define Standard_DimensionMismatch_Raise_if(CONDITION, MESSAGE)
#else
#define Standard_DimensionMismatch_Raise_if(CONDITION, MESSAGE)                                                        \
  if (CONDITION)                                                                                                       \
    throw Standard_DimensionMismatch(MESSAGE);
#endif

TKMATHLITE_NS_BEGIN
DEFINE_STANDARD_EXCEPTION(Standard_DimensionMismatch, Standard_DimensionError)
TKMATHLITE_NS_END

#endif
