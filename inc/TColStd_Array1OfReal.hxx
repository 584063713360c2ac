// TKMath-lite: TColStd_Array1OfReal, the array of doubles with user-defined bounds.
#ifndef TKMathLite_TColStd_Array1OfReal_hxx
#define TKMathLite_TColStd_Array1OfReal_hxx

#include "Standard_Real.hxx"
#include "NCollection_Array1.hxx"

TKMATHLITE_NS_BEGIN
typedef NCollection_Array1<Standard_Real> TColStd_Array1OfReal;
TKMATHLITE_NS_END

#endif
