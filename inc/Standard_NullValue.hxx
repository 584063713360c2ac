// TKMath-lite: Standard_NullValue, raised when a value that must not be null is null.
#ifndef TKMathLite_Standard_NullValue_hxx
#define TKMathLite_Standard_NullValue_hxx

#include "Standard_DefineException.hxx"
#include "Standard_SStream.hxx"
#include "Standard_RangeError.hxx"

//! Throws Standard_NullValue when CONDITION holds, unless No_Exception or No_Standard_NullValue is defined.
#if defined(No_Exception) || defined(No_Standard_NullValue)
#define Standard_NullValue_Raise_if(CONDITION, MESSAGE)
#else
#define Standard_NullValue_Raise_if(CONDITION, MESSAGE)                                                                \
  if (CONDITION)                                                                                                       \
    throw Standard_NullValue(MESSAGE);
#endif

TKMATHLITE_NS_BEGIN
DEFINE_STANDARD_EXCEPTION(Standard_NullValue, Standard_RangeError)
TKMATHLITE_NS_END

#endif
