// TKMath-lite: Standard_Address, declared with the other primitive typedefs.
#ifndef TKMathLite_Standard_Address_hxx
#define TKMathLite_Standard_Address_hxx
#include "Standard_Integer.hxx"
#endif
