// TKMath-lite internal: sine and cosine of one angle in one call, for the rotation members.
#ifndef TKMathLite_TKMathLite_SinCos_hxx
#define TKMathLite_TKMathLite_SinCos_hxx

#include "Standard_TypeDef.hxx"

#include <cmath>
#include <math.h>

TKMATHLITE_NS_BEGIN

namespace TKMathLite_SinCos
{
//! Sine and cosine of one angle. glibc's sincos runs the very code of its sin and cos (same values,
//! bit for bit): one call instead of two, one argument reduction for large angles. Elsewhere, two calls.
inline void SinCos(const Standard_Real theAngle, Standard_Real& theSin, Standard_Real& theCos)
{
#if defined(__GLIBC__)
  ::sincos(theAngle, &theSin, &theCos);
#else
  theSin = std::sin(theAngle);
  theCos = std::cos(theAngle);
#endif
}
} // namespace TKMathLite_SinCos

TKMATHLITE_NS_END

#endif
