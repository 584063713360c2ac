// TKMath-lite: Standard_Size, declared with the other primitive typedefs.
#ifndef TKMathLite_Standard_Size_hxx
#define TKMathLite_Standard_Size_hxx
#include "Standard_Integer.hxx"
#endif
