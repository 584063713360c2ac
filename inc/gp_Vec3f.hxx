// TKMath-lite: gp_Vec3f, the three-component vector of floats.
#ifndef TKMathLite_gp_Vec3f_hxx
#define TKMathLite_gp_Vec3f_hxx

#include "NCollection_Vec3.hxx"

TKMATHLITE_NS_BEGIN
typedef NCollection_Vec3<Standard_ShortReal> gp_Vec3f;
TKMATHLITE_NS_END

#endif
