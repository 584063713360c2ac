// TKMath-lite comparison cases: gp_Torus against OCCT 7.6.3, every public member.
#include "harness/Compare_Build.hxx"
#include "harness/Compare_BuildElementary.hxx"
#include "harness/Compare_Frames.hxx"

#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>
#include <gp_Pnt.hxx>
#include <gp_Torus.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>
#include <Standard_DimensionError.hxx>
#include <TColStd_Array1OfReal.hxx>

#include <climits>

CMP_SIDE_BEGIN

CMP_CASE(gp_Torus, "gp_Torus()", random)
{
  (void)in;
  emit(out, gp_Torus());
}

CMP_CASE(gp_Torus, "gp_Torus(gp_Ax3, Standard_Real, Standard_Real)", random)
{
  const gp_Ax3 aFrame = frame3(in);
  const double aMajor = cmp::radius(in);
  emit(out, gp_Torus(aFrame, aMajor, cmp::radius(in)));
}

CMP_CASE(gp_Torus, "SetAxis(gp_Ax1)", random)
{
  gp_Torus aTorus = torus(in);
  const gp_Ax1 anAxis = axisNear(in, aTorus.Position());
  emitAfter(out, aTorus, [&] { aTorus.SetAxis(anAxis); });
}

CMP_CASE(gp_Torus, "SetLocation(gp_Pnt)", random)
{
  gp_Torus aTorus = torus(in);
  aTorus.SetLocation(pnt(in));
  emit(out, aTorus);
}

CMP_CASE(gp_Torus, "SetMajorRadius(Standard_Real)", random)
{
  // Sometimes the minor radius itself, or a hair above it (the check is major - minor <= gp::Resolution()).
  gp_Torus aTorus = torus(in);
  double aRadius = cmp::radius(in);
  switch (in.pick(4))
  {
  case 0:
    aRadius = aTorus.MinorRadius();
    break;
  case 1:
    aRadius = aTorus.MinorRadius() + (in.flag() ? DBL_MIN : 2.0 * DBL_MIN);
    break;
  default:
    break;
  }
  emitAfter(out, aTorus, [&] { aTorus.SetMajorRadius(aRadius); });
}

CMP_CASE(gp_Torus, "SetMinorRadius(Standard_Real)", random)
{
  gp_Torus aTorus = torus(in);
  double aRadius = cmp::radius(in);
  switch (in.pick(4))
  {
  case 0:
    aRadius = aTorus.MajorRadius();
    break;
  case 1:
    aRadius = aTorus.MajorRadius() - (in.flag() ? DBL_MIN : 2.0 * DBL_MIN);
    break;
  default:
    break;
  }
  emitAfter(out, aTorus, [&] { aTorus.SetMinorRadius(aRadius); });
}

CMP_CASE(gp_Torus, "SetPosition(gp_Ax3)", random)
{
  gp_Torus aTorus = torus(in);
  aTorus.SetPosition(frame3(in));
  emit(out, aTorus);
}

CMP_CASE(gp_Torus, "Area() const", random) { out.put(torus(in).Area()); }

CMP_CASE(gp_Torus, "UReverse()", random)
{
  gp_Torus aTorus = torus(in);
  aTorus.UReverse();
  emit(out, aTorus);
}

CMP_CASE(gp_Torus, "VReverse()", random)
{
  gp_Torus aTorus = torus(in);
  aTorus.VReverse();
  emit(out, aTorus);
}

CMP_CASE(gp_Torus, "Direct() const", random) { out.put(torus(in).Direct()); }

CMP_CASE(gp_Torus, "Axis() const", random) { emit(out, torus(in).Axis()); }

CMP_CASE(gp_Torus, "Location() const", random) { emit(out, torus(in).Location()); }

CMP_CASE(gp_Torus, "Position() const", random) { emit(out, torus(in).Position()); }

CMP_CASE(gp_Torus, "MajorRadius() const", random) { out.put(torus(in).MajorRadius()); }

CMP_CASE(gp_Torus, "MinorRadius() const", random) { out.put(torus(in).MinorRadius()); }

CMP_CASE(gp_Torus, "Volume() const", random) { out.put(torus(in).Volume()); }

CMP_CASE(gp_Torus, "XAxis() const", random) { emit(out, torus(in).XAxis()); }

CMP_CASE(gp_Torus, "YAxis() const", random) { emit(out, torus(in).YAxis()); }

CMP_CASE(gp_Torus, "Mirror(gp_Pnt)", random)
{
  gp_Torus aTorus = torus(in);
  emitAfter(out, aTorus, [&] { aTorus.Mirror(pnt(in)); });
}

CMP_CASE(gp_Torus, "Mirror(gp_Pnt)", self)
{
  gp_Torus aTorus = torus(in);
  emitAfter(out, aTorus, [&] { aTorus.Mirror(aTorus.Location()); });
}

CMP_CASE(gp_Torus, "Mirrored(gp_Pnt) const", random)
{
  const gp_Torus aTorus = torus(in);
  emit(out, aTorus.Mirrored(pnt(in)));
  emit(out, aTorus);
}

CMP_CASE(gp_Torus, "Mirror(gp_Ax1)", random)
{
  gp_Torus aTorus = torus(in);
  emitAfter(out, aTorus, [&] { aTorus.Mirror(axisNear(in, aTorus.Position())); });
}

CMP_CASE(gp_Torus, "Mirror(gp_Ax1)", self)
{
  gp_Torus aTorus = torus(in);
  emitAfter(out, aTorus, [&] { aTorus.Mirror(aTorus.Axis()); });
}

CMP_CASE(gp_Torus, "Mirrored(gp_Ax1) const", random)
{
  const gp_Torus aTorus = torus(in);
  emit(out, aTorus.Mirrored(axisNear(in, aTorus.Position())));
  emit(out, aTorus);
}

CMP_CASE(gp_Torus, "Mirrored(gp_Ax1) const", self)
{
  const gp_Torus aTorus = torus(in);
  emit(out, aTorus.Mirrored(aTorus.Axis()));
}

CMP_CASE(gp_Torus, "Mirror(gp_Ax2)", random)
{
  gp_Torus aTorus = torus(in);
  emitAfter(out, aTorus, [&] { aTorus.Mirror(frame2(in)); });
}

CMP_CASE(gp_Torus, "Mirror(gp_Ax2)", self)
{
  gp_Torus aTorus = torus(in);
  emitAfter(out, aTorus, [&] { aTorus.Mirror(aTorus.Position().Ax2()); });
}

CMP_CASE(gp_Torus, "Mirrored(gp_Ax2) const", random)
{
  const gp_Torus aTorus = torus(in);
  emit(out, aTorus.Mirrored(frame2(in)));
  emit(out, aTorus);
}

CMP_CASE(gp_Torus, "Mirrored(gp_Ax2) const", self)
{
  const gp_Torus aTorus = torus(in);
  emit(out, aTorus.Mirrored(aTorus.Position().Ax2()));
}

CMP_CASE(gp_Torus, "Rotate(gp_Ax1, Standard_Real)", random)
{
  gp_Torus aTorus = torus(in);
  const gp_Ax1 anAxis = ax1(in);
  emitAfter(out, aTorus, [&] { aTorus.Rotate(anAxis, in.angle()); });
}

CMP_CASE(gp_Torus, "Rotated(gp_Ax1, Standard_Real) const", random)
{
  const gp_Torus aTorus = torus(in);
  const gp_Ax1 anAxis = ax1(in);
  emit(out, aTorus.Rotated(anAxis, in.angle()));
}

CMP_CASE(gp_Torus, "Scale(gp_Pnt, Standard_Real)", random)
{
  gp_Torus aTorus = torus(in);
  const gp_Pnt aCentre = pnt(in);
  emitAfter(out, aTorus, [&] { aTorus.Scale(aCentre, in.real()); });
}

CMP_CASE(gp_Torus, "Scaled(gp_Pnt, Standard_Real) const", random)
{
  const gp_Torus aTorus = torus(in);
  const gp_Pnt aCentre = pnt(in);
  emit(out, aTorus.Scaled(aCentre, in.real()));
}

CMP_CASE(gp_Torus, "Transform(gp_Trsf)", random)
{
  gp_Torus aTorus = torus(in);
  const gp_Trsf aT = trsf(in);
  emitAfter(out, aTorus, [&] { aTorus.Transform(aT); });
}

CMP_CASE(gp_Torus, "Transformed(gp_Trsf) const", random)
{
  const gp_Torus aTorus = torus(in);
  emit(out, aTorus.Transformed(trsf(in)));
}

CMP_CASE(gp_Torus, "Translate(gp_Vec)", random)
{
  gp_Torus aTorus = torus(in);
  aTorus.Translate(vec(in));
  emit(out, aTorus);
}

CMP_CASE(gp_Torus, "Translated(gp_Vec) const", random)
{
  const gp_Torus aTorus = torus(in);
  emit(out, aTorus.Translated(vec(in)));
}

CMP_CASE(gp_Torus, "Translate(gp_Pnt, gp_Pnt)", random)
{
  gp_Torus aTorus = torus(in);
  const gp_Pnt aFrom = pnt(in);
  const gp_Pnt aTo = pnt(in);
  aTorus.Translate(aFrom, aTo);
  emit(out, aTorus);
}

CMP_CASE(gp_Torus, "Translated(gp_Pnt, gp_Pnt) const", random)
{
  const gp_Torus aTorus = torus(in);
  const gp_Pnt aFrom = pnt(in);
  const gp_Pnt aTo = pnt(in);
  emit(out, aTorus.Translated(aFrom, aTo));
}

CMP_CASE(gp_Torus, "Coefficients(TColStd_Array1OfReal) const", random)
{
  // Arrays of 35 values from various lower bounds, longer ones (the rest must stay untouched), shorter
  // ones and the empty default array (Standard_DimensionError, nothing written).
  const gp_Torus aTorus = torus(in);
  static const int kLowers[] = {1, 0, -7, 100, INT_MIN / 2};
  static const int kLengths[] = {35, 35, 35, 36, 40, 34, 1};
  const int aLower = kLowers[in.pick(5)];
  const int aLength = kLengths[in.pick(7)];
  TColStd_Array1OfReal aDefault;
  TColStd_Array1OfReal aSized(aLower, aLower + aLength - 1);
  TColStd_Array1OfReal& aCoef = in.pick(12) == 0 ? aDefault : aSized;
  for (int i = aCoef.Lower(); i <= aCoef.Upper(); ++i)
  {
    aCoef(i) = -12345.0;
  }
  out.put(aCoef.Length());
  try
  {
    aTorus.Coefficients(aCoef);
  }
  catch (const Standard_Failure&)
  {
    for (int i = aCoef.Lower(); i <= aCoef.Upper(); ++i)
    {
      out.put(aCoef(i));
    }
    throw;
  }
  for (int i = aCoef.Lower(); i <= aCoef.Upper(); ++i)
  {
    out.put(aCoef(i));
  }
}

CMP_SIDE_END
