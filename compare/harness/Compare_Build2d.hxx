// TKMath-lite comparison suite: builders of the 2D gp objects from the input draws, and their emitters.
//
// The 2D counterpart of Compare_Build.hxx, compiled once per side in the same way: the builders use only
// constructors and setters (and, for the transformation forms no 2D setter makes, the conversions through
// gp_Trsf), so both sides build the same objects from the same draws. note() records a case's inputs for the
// failure messages of the report (they are not compared).
#ifndef TKMathLite_Compare_Build2d_hxx
#define TKMathLite_Compare_Build2d_hxx

#include "harness/Compare_Build.hxx"

#include <cmath>

#include <gp_Mat2d.hxx>
#include <gp_XY.hxx>

namespace CMP_SIDE_NS
{

inline gp_XY xy(cmp::In& in)
{
  const double aX = in.real();
  const double aY = in.real();
  return gp_XY(aX, aY);
}

//! Plane matrices: general draws, rotations, singular ones (dependent rows, a null row or column, the null
//! matrix), diagonal and scalar ones.
inline gp_Mat2d mat2d(cmp::In& in)
{
  gp_Mat2d aM;
  switch (in.pick(8))
  {
  case 0:
    aM.SetRotation(in.angle());
    return aM;
  case 1:
  {
    const double a = in.real(), b = in.real(), k = in.real();
    aM.SetRows(gp_XY(a, b), gp_XY(k * a, k * b));
    return aM;
  }
  case 2:
  {
    const double a = in.real(), b = in.real();
    if (in.flag())
    {
      aM.SetCols(gp_XY(a, b), gp_XY(0.0, in.flag() ? -0.0 : 0.0));
    }
    else
    {
      aM.SetRows(gp_XY(0.0, 0.0), gp_XY(a, b));
    }
    return aM;
  }
  case 3:
  {
    const double a = in.real(), b = in.real();
    aM.SetDiagonal(a, b);
    return aM;
  }
  case 4:
    if (in.flag())
    {
      aM.SetScale(in.real());
    }
    else if (in.flag())
    {
      aM.SetIdentity();
    }
    return aM;
  default:
  {
    const double a11 = in.real(), a12 = in.real(), a21 = in.real(), a22 = in.real();
    aM.SetRows(gp_XY(a11, a12), gp_XY(a21, a22));
    return aM;
  }
  }
}

inline void emit(cmp::Out& out, const gp_XY& theV)
{
  out.put(theV.X());
  out.put(theV.Y());
}
inline void emit(cmp::Out& out, const gp_Mat2d& theM)
{
  for (int i = 1; i <= 2; ++i)
  {
    for (int j = 1; j <= 2; ++j)
    {
      out.put(theM.Value(i, j));
    }
  }
}
//! Records theValue (anything emit() takes) as an input of the call: printed with a failure, not compared.
template <class Value> void note(cmp::Out& out, const Value& theValue)
{
  cmp::Out aScratch;
  emit(aScratch, theValue);
  out.inputs.insert(out.inputs.end(), aScratch.values.begin(), aScratch.values.end());
}

} // namespace CMP_SIDE_NS

#endif
