// TKMath-lite: Standard_Boolean, declared with the other primitive typedefs.
#ifndef TKMathLite_Standard_Boolean_hxx
#define TKMathLite_Standard_Boolean_hxx
#include "Standard_TypeDef.hxx"
#endif
