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

#include <gp.hxx>
#include <gp_Ax22d.hxx>
#include <gp_Ax2d.hxx>
#include <gp_Dir2d.hxx>
#include <gp_GTrsf2d.hxx>
#include <gp_Mat2d.hxx>
#include <gp_Pnt2d.hxx>
#include <gp_Trsf.hxx>
#include <gp_Trsf2d.hxx>
#include <gp_TrsfForm.hxx>
#include <gp_Vec2d.hxx>
#include <gp_XY.hxx>

namespace CMP_SIDE_NS
{

//! A plane unit vector, or, in the wide, special and mixed families, sometimes none: random angles, the
//! four axes, nearly an axis, ties such as (1, 1) / sqrt(2), tiny or huge multiples of a unit vector, raw draws.
CMP_BUILDER inline void unit2(cmp::In& in, double& theX, double& theY)
{
  const cmp::Mode aMode = in.mode();
  int aKind = in.pick(6);
  if ((aMode == cmp::Mode::Special || aMode == cmp::Mode::Mixed || aMode == cmp::Mode::Wide) && in.pick(3) == 0)
  {
    aKind = 6;
  }
  switch (aKind)
  {
  case 0:
  case 1:
  {
    const double anAngle = 2.0 * M_PI * in.unitInterval();
    theX = std::cos(anAngle);
    theY = std::sin(anAngle);
    return;
  }
  case 2:
  case 3:
  {
    const double aSign = in.flag() ? 1.0 : -1.0;
    const bool isX = in.flag();
    theX = isX ? aSign : 0.0;
    theY = isX ? 0.0 : aSign;
    if (aKind == 3)
    {
      const double aHair = (in.flag() ? 1.0 : -1.0) * (in.pick(2) == 0 ? 1e-9 : 1e-17);
      (isX ? theY : theX) += aHair;
    }
    return;
  }
  case 4:
  {
    theX = in.tie();
    theY = in.tie();
    if (theX == 0.0 && theY == 0.0)
    {
      theY = 1.0;
    }
    const double aLen = std::sqrt(theX * theX + theY * theY);
    theX /= aLen;
    theY /= aLen;
    return;
  }
  case 5:
  {
    const double anAngle = 2.0 * M_PI * in.unitInterval();
    const double aScale = in.pick(2) == 0 ? 1e-200 : 1e200;
    theX = aScale * std::cos(anAngle);
    theY = aScale * std::sin(anAngle);
    return;
  }
  default:
    theX = in.any();
    theY = in.any();
    return;
  }
}

CMP_BUILDER inline gp_XY xy(cmp::In& in)
{
  const double aX = in.real();
  const double aY = in.real();
  return gp_XY(aX, aY);
}

CMP_BUILDER inline gp_Vec2d vec2d(cmp::In& in) { return gp_Vec2d(xy(in)); }

CMP_BUILDER inline gp_Pnt2d pnt2d(cmp::In& in) { return gp_Pnt2d(xy(in)); }

//! A direction from unit2(): unit vectors of every kind, sometimes raw pairs (which may throw
//! Standard_ConstructionError for a null vector, on both sides).
CMP_BUILDER inline gp_Dir2d dir2d(cmp::In& in)
{
  double aX = 0.0, aY = 0.0;
  unit2(in, aX, aY);
  return gp_Dir2d(aX, aY);
}

//! A second direction related to theD: the same, opposite, normal either way, a hair off, or independent.
CMP_BUILDER inline gp_Dir2d relatedDir2d(cmp::In& in, const gp_Dir2d& theD)
{
  switch (in.pick(8))
  {
  case 0:
    return theD;
  case 1:
    return theD.Reversed();
  case 2:
    return gp_Dir2d(-theD.Y(), theD.X());
  case 3:
    return gp_Dir2d(theD.Y(), -theD.X());
  case 4:
  {
    const double aHair = (in.flag() ? 1.0 : -1.0) * (in.pick(2) == 0 ? 1e-9 : 1e-15);
    return gp_Dir2d(theD.X() - aHair * theD.Y(), theD.Y() + aHair * theD.X());
  }
  default:
    return dir2d(in);
  }
}

//! A second vector related to theV: parallel or antiparallel multiples, normal, a hair off, null, or independent.
CMP_BUILDER inline gp_Vec2d relatedVec2d(cmp::In& in, const gp_Vec2d& theV)
{
  switch (in.pick(8))
  {
  case 0:
    return theV.Multiplied(1.0 + in.ordinary() * 1e-12);
  case 1:
    return theV.Multiplied(-std::fabs(in.ordinary()));
  case 2:
    return gp_Vec2d(in.flag() ? -0.0 : 0.0, 0.0);
  case 3:
    return gp_Vec2d(-theV.Y(), theV.X());
  case 4:
    return gp_Vec2d(theV.X() + in.ordinary() * 1e-9, theV.Y());
  default:
    return vec2d(in);
  }
}

//! Plane matrices: general draws, rotations, singular ones (dependent rows, a null row or column, the null
//! matrix), diagonal and scalar ones.
CMP_BUILDER inline gp_Mat2d mat2d(cmp::In& in)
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

CMP_BUILDER inline gp_Ax2d ax2d(cmp::In& in)
{
  const gp_Pnt2d aP = pnt2d(in);
  const gp_Dir2d aD = dir2d(in);
  return gp_Ax2d(aP, aD);
}

//! Plane frames of either sense, through each constructor; the two-direction one with directions of
//! every relation (parallel ones included).
CMP_BUILDER inline gp_Ax22d ax22d(cmp::In& in)
{
  switch (in.pick(5))
  {
  case 0:
    return gp_Ax22d();
  case 1:
  {
    const gp_Pnt2d aP = pnt2d(in);
    const gp_Dir2d aX = dir2d(in);
    const gp_Dir2d aY = relatedDir2d(in, aX);
    return gp_Ax22d(aP, aX, aY);
  }
  case 2:
  {
    const gp_Ax2d anA = ax2d(in);
    return gp_Ax22d(anA, in.flag());
  }
  default:
  {
    const gp_Pnt2d aP = pnt2d(in);
    const gp_Dir2d aV = dir2d(in);
    return gp_Ax22d(aP, aV, in.flag());
  }
  }
}

//! Plane transformations of the forms the 2D setters make (identity, translation, rotation, scale, point and
//! line mirrors, compound ones from frames, coefficients and products), then sometimes a changed scale
//! factor or translation part; some setters throw on bad draws (a null determinant), on both sides.
CMP_BUILDER inline gp_Trsf2d trsf2dBySetters(cmp::In& in)
{
  gp_Trsf2d aT;
  switch (in.pick(12))
  {
  case 0:
    break;
  case 1:
    aT.SetTranslation(vec2d(in));
    break;
  case 2:
  {
    const gp_Pnt2d aP1 = pnt2d(in);
    const gp_Pnt2d aP2 = pnt2d(in);
    aT.SetTranslation(aP1, aP2);
    break;
  }
  case 3:
  {
    const gp_Pnt2d aP = in.flag() ? gp_Pnt2d(0.0, 0.0) : pnt2d(in);
    aT.SetRotation(aP, in.angle());
    break;
  }
  case 4:
  {
    const gp_Pnt2d aP = pnt2d(in);
    aT.SetScale(aP, in.real());
    break;
  }
  case 5:
    aT.SetMirror(pnt2d(in));
    break;
  case 6:
    aT.SetMirror(ax2d(in));
    break;
  case 7:
  {
    const gp_Ax2d aFrom = ax2d(in);
    const gp_Ax2d aTo = ax2d(in);
    aT.SetTransformation(aFrom, aTo);
    break;
  }
  case 8:
    aT.SetTransformation(ax2d(in));
    break;
  case 9:
  {
    double a[6];
    for (int i = 0; i < 6; ++i)
    {
      a[i] = in.real();
    }
    aT.SetValues(a[0], a[1], a[2], a[3], a[4], a[5]);
    break;
  }
  default:
  {
    const gp_Pnt2d aCentre = pnt2d(in);
    aT.SetRotation(aCentre, in.angle());
    gp_Trsf2d aScale;
    const gp_Pnt2d aP = pnt2d(in);
    aScale.SetScale(aP, in.real());
    aT.Multiply(aScale);
    break;
  }
  }
  switch (in.pick(8))
  {
  case 0:
    aT.SetScaleFactor(in.real());
    break;
  case 1:
    aT.SetTranslationPart(vec2d(in));
    break;
  default:
    break;
  }
  return aT;
}

//! theT with its form replaced by theForm, through gp_Trsf (the only way to a form no 2D setter makes:
//! gp_Ax2Mirror, gp_Other, values outside the enumeration, or a form that does not match the matrix).
inline gp_Trsf2d withForm(const gp_Trsf2d& theT, const gp_TrsfForm theForm)
{
  gp_Trsf aT3d(theT);
  aT3d.SetForm(theForm);
  return gp_Trsf2d(aT3d);
}

//! Plane transformations of every form: the setters' forms; in one case of four any form value (in.form()
//! through trsfForm, so also gp_Ax2Mirror, gp_Other and values outside the enumeration); in one of eight the
//! XY part of a 3D transformation, whose 2x2 block need not be orthogonal nor match the form.
CMP_BUILDER inline gp_Trsf2d trsf2d(cmp::In& in)
{
  if (in.pick(8) == 0)
  {
    return gp_Trsf2d(trsf(in));
  }
  const gp_Trsf2d aT = trsf2dBySetters(in);
  if (in.pick(4) == 0)
  {
    return withForm(aT, trsfForm(in.form()));
  }
  return aT;
}

//! Number of kinds trsf2dOfKind() can build: the nine forms plus a value outside the enumeration.
const int kTrsf2dKinds = 10;

//! A plane transformation of the given kind: 0..8 the gp_TrsfForm of the same value (with a matching matrix
//! where a setter makes that form), 9 a form outside the enumeration. Rotations sometimes carry a null
//! translation (+0 or -0), for the branches of Multiply and Power that test it.
CMP_BUILDER inline gp_Trsf2d trsf2dOfKind(cmp::In& in, const int theKind)
{
  gp_Trsf2d aT;
  switch (theKind)
  {
  case 0:
    break;
  case 1:
  {
    const gp_Pnt2d aP = in.pick(3) == 0 ? gp_Pnt2d(in.flag() ? -0.0 : 0.0, 0.0) : pnt2d(in);
    aT.SetRotation(aP, in.angle());
    break;
  }
  case 2:
    aT.SetTranslation(vec2d(in));
    break;
  case 3:
    aT.SetMirror(pnt2d(in));
    break;
  case 4:
    aT.SetMirror(ax2d(in));
    break;
  case 5:
    aT = withForm(trsf2dBySetters(in), gp_Ax2Mirror);
    break;
  case 6:
  {
    const gp_Pnt2d aP = pnt2d(in);
    aT.SetScale(aP, in.pick(3) == 0 ? in.ordinary() : in.real());
    break;
  }
  case 7:
  {
    switch (in.pick(3))
    {
    case 0:
    {
      const gp_Ax2d aFrom = ax2d(in);
      const gp_Ax2d aTo = ax2d(in);
      aT.SetTransformation(aFrom, aTo);
      break;
    }
    case 1:
      aT.SetTransformation(ax2d(in));
      break;
    default:
      aT = withForm(trsf2dBySetters(in), gp_CompoundTrsf);
      break;
    }
    if (in.pick(3) == 0)
    {
      aT.SetScaleFactor(in.pick(2) == 0 ? in.ordinary() : in.real());
    }
    break;
  }
  case 8:
    aT = withForm(trsf2dBySetters(in), gp_Other);
    break;
  default:
  {
    static const int kOutside[] = {-1, 9, 12, 100};
    aT = withForm(trsf2dBySetters(in), trsfForm(kOutside[in.pick(4)]));
    break;
  }
  }
  return aT;
}

//! The transformation of the kind the case index selects (the cases walk through every kind in turn).
CMP_BUILDER inline gp_Trsf2d trsf2dOfCase(cmp::In& in) { return trsf2dOfKind(in, in.caseIndex() % kTrsf2dKinds); }

//! The second of a pair: its kind changes every kTrsf2dKinds cases, so that trsf2dOfCase() then
//! pairedTrsf2dOfCase() meet every pair of kinds.
CMP_BUILDER inline gp_Trsf2d pairedTrsf2dOfCase(cmp::In& in)
{
  return trsf2dOfKind(in, (in.caseIndex() / kTrsf2dKinds) % kTrsf2dKinds);
}

//! A plane transformation of any kind: the setter builder, or one of trsf2dOfKind's.
CMP_BUILDER inline gp_Trsf2d anyTrsf2d(cmp::In& in)
{
  if (in.pick(2) == 0)
  {
    return trsf2d(in);
  }
  return trsf2dOfKind(in, in.pick(kTrsf2dKinds));
}

//! General plane transformations: the identity, any gp_Trsf2d, a matrix and a translation, affinities,
//! entries set one by one; then sometimes a new vectorial or translation part.
CMP_BUILDER inline gp_GTrsf2d gtrsf2d(cmp::In& in)
{
  gp_GTrsf2d aG;
  switch (in.pick(7))
  {
  case 0:
    break;
  case 1:
  case 2:
    aG = gp_GTrsf2d(anyTrsf2d(in));
    break;
  case 3:
  {
    const gp_Mat2d aM = mat2d(in);
    aG = gp_GTrsf2d(aM, xy(in));
    break;
  }
  case 4:
  {
    const gp_Ax2d anA = ax2d(in);
    aG.SetAffinity(anA, in.pick(3) == 0 ? in.ordinary() : in.real());
    break;
  }
  case 5:
  {
    aG.SetTrsf2d(anyTrsf2d(in));
    const int aCount = 1 + in.pick(3);
    for (int i = 0; i < aCount; ++i)
    {
      const int aRow = 1 + in.pick(2);
      const int aCol = 1 + in.pick(3);
      aG.SetValue(aRow, aCol, in.real());
    }
    break;
  }
  default:
    aG.SetTrsf2d(trsf2dOfCase(in));
    break;
  }
  switch (in.pick(8))
  {
  case 0:
    aG.SetVectorialPart(mat2d(in));
    break;
  case 1:
    aG.SetTranslationPart(xy(in));
    break;
  default:
    break;
  }
  return aG;
}

inline void emit(cmp::Out& out, const gp_XY& theV)
{
  out.put(theV.X());
  out.put(theV.Y());
}
inline void emit(cmp::Out& out, const gp_Vec2d& theV) { emit(out, theV.XY()); }
inline void emit(cmp::Out& out, const gp_Dir2d& theV) { emit(out, theV.XY()); }
inline void emit(cmp::Out& out, const gp_Pnt2d& theV) { emit(out, theV.XY()); }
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
inline void emit(cmp::Out& out, const gp_Ax2d& theA)
{
  emit(out, theA.Location());
  emit(out, theA.Direction());
}
inline void emit(cmp::Out& out, const gp_Ax22d& theA)
{
  emit(out, theA.Location());
  emit(out, theA.XDirection());
  emit(out, theA.YDirection());
}
inline void emit(cmp::Out& out, const gp_Trsf2d& theT)
{
  out.put(static_cast<int>(theT.Form()));
  out.put(theT.ScaleFactor());
  emit(out, theT.HVectorialPart());
  emit(out, theT.TranslationPart());
}
//! The form, the matrix, the translation, and the four entries Value(i, j), which carry the hidden scale
//! factor for every form but gp_Other.
inline void emit(cmp::Out& out, const gp_GTrsf2d& theG)
{
  out.put(static_cast<int>(theG.Form()));
  emit(out, theG.VectorialPart());
  emit(out, theG.TranslationPart());
  for (int i = 1; i <= 2; ++i)
  {
    for (int j = 1; j <= 2; ++j)
    {
      out.put(theG.Value(i, j));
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
