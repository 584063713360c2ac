// TKMath-lite: the primitive types of the Standard layer and the helpers that come with them, in one include.
#ifndef TKMathLite_Standard_PrimitiveTypes_hxx
#define TKMathLite_Standard_PrimitiveTypes_hxx

#include <stddef.h>
#include <stdlib.h>
#include "Standard_Macro.hxx"
#include "Standard_Boolean.hxx"
#include "Standard_Integer.hxx"
#include "Standard_Real.hxx"
#include "Standard_Character.hxx"
#include "Standard_CString.hxx"
#include "Standard_Address.hxx"

#endif
