// TKMath-lite: Standard_OutOfRange, raised for an index outside its bounds.
#ifndef TKMathLite_Standard_OutOfRange_hxx
#define TKMathLite_Standard_OutOfRange_hxx

#include "Standard_DefineException.hxx"
#include "Standard_SStream.hxx"
#include "Standard_RangeError.hxx"

//! Throws Standard_OutOfRange when CONDITION holds, whatever the No_Exception family says.
#define Standard_OutOfRange_Always_Raise_if(CONDITION, MESSAGE)                                                        \
  if (CONDITION)                                                                                                       \
    throw Standard_OutOfRange(MESSAGE);

//! Throws Standard_OutOfRange when CONDITION holds, unless No_Exception or No_Standard_OutOfRange is defined.
#if defined(No_Exception) || defined(No_Standard_OutOfRange)
#define Standard_OutOfRange_Raise_if(CONDITION, MESSAGE)
#else
#define Standard_OutOfRange_Raise_if(CONDITION, MESSAGE) Standard_OutOfRange_Always_Raise_if(CONDITION, MESSAGE)
#endif

TKMATHLITE_NS_BEGIN
DEFINE_STANDARD_EXCEPTION(Standard_OutOfRange, Standard_RangeError)
TKMATHLITE_NS_END

#endif
