// TKMath-lite: gp_Vec2f, the two-component vector of floats.
#ifndef TKMathLite_gp_Vec2f_hxx
#define TKMathLite_gp_Vec2f_hxx

#include "NCollection_Vec2.hxx"

TKMATHLITE_NS_BEGIN
typedef NCollection_Vec2<Standard_ShortReal> gp_Vec2f;
TKMATHLITE_NS_END

#endif
