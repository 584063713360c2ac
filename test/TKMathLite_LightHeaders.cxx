// TKMath-lite: with TKMATHLITE_LIGHT_HEADERS (defined for this file by the build), the gp headers parse
// without the heavy standard headers (built, never run for results).
//
// A file including gp_Quaternion.hxx and gp_Trsf.hxx must then not pull in <iostream>, <sstream>, <string>,
// <cmath> or <type_traits>: together they cost several times what our own declarations cost to parse
// (bench/compile_weight.sh). User code in this mode includes what it uses.
#if !defined(TKMATHLITE_LIGHT_HEADERS)
#error "build this file with -DTKMATHLITE_LIGHT_HEADERS"
#endif
#include <gp_Quaternion.hxx>
#include <gp_Trsf.hxx>

#if defined(_GLIBCXX_IOSTREAM) || defined(_GLIBCXX_SSTREAM) || defined(_GLIBCXX_STRING) || defined(_GLIBCXX_CMATH) ||  \
    defined(_GLIBCXX_TYPE_TRAITS) || defined(_GLIBCXX_OSTREAM)
#error "a heavy standard header is reachable from gp_Quaternion.hxx or gp_Trsf.hxx"
#endif

int main()
{
  gp_Quaternion aRotation;
  aRotation.SetVectorAndAngle(gp_Vec(0.0, 0.0, 1.0), M_PI_2);
  gp_Trsf aTrsf;
  aTrsf.SetRotation(aRotation);
  const gp_Pnt aPoint = gp_Pnt(1.0, 0.0, 0.0).Transformed(aTrsf);
  // A quarter turn about Z takes (1, 0, 0) to about (0, 1, 0).
  return Abs(aPoint.X()) < 1e-15 && Abs(aPoint.Y() - 1.0) < 1e-15 ? 0 : 1;
}
