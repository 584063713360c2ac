// TKMath-lite comparison suite: builders of gp objects from the input draws, and their emitters.
//
// Compiled once per side (the names below resolve to OCCT's classes or to the clone's). The builders use
// only constructors and setters, so both sides build the same objects from the same draws.
#ifndef TKMathLite_Compare_Build_hxx
#define TKMathLite_Compare_Build_hxx

#include "harness/Compare_Side.hxx"

#include <sstream>
#include <string>

#include <Precision.hxx>
#include <gp.hxx>
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>
#include <gp_Dir.hxx>
#include <gp_EulerSequence.hxx>
#include <gp_Mat.hxx>
#include <gp_Pnt.hxx>
#include <gp_Quaternion.hxx>
#include <gp_Trsf.hxx>
#include <gp_TrsfForm.hxx>
#include <gp_Vec.hxx>
#include <gp_XYZ.hxx>

namespace CMP_SIDE_NS
{

CMP_BUILDER inline gp_XYZ xyz(cmp::In& in)
{
  const double aX = in.real();
  const double aY = in.real();
  const double aZ = in.real();
  return gp_XYZ(aX, aY, aZ);
}

CMP_BUILDER inline gp_Vec vec(cmp::In& in) { return gp_Vec(xyz(in)); }

CMP_BUILDER inline gp_Pnt pnt(cmp::In& in) { return gp_Pnt(xyz(in)); }

//! A direction from in.unit(): unit vectors of every kind, sometimes raw triples (which may throw
//! Standard_ConstructionError for a null vector, on both sides).
CMP_BUILDER inline gp_Dir dir(cmp::In& in)
{
  double aX = 0.0, aY = 0.0, aZ = 0.0;
  in.unit(aX, aY, aZ);
  return gp_Dir(aX, aY, aZ);
}

//! The rotation matrix of the unit quaternion (x, y, z, w), written out in harness arithmetic.
CMP_BUILDER inline gp_Mat matrixOfQuaternion(double theX, double theY, double theZ, double theW)
{
  const double xx = theX * theX, yy = theY * theY, zz = theZ * theZ;
  const double xy = theX * theY, xz = theX * theZ, yz = theY * theZ;
  const double wx = theW * theX, wy = theW * theY, wz = theW * theZ;
  return gp_Mat(1.0 - 2.0 * (yy + zz), 2.0 * (xy - wz), 2.0 * (xz + wy), 2.0 * (xy + wz), 1.0 - 2.0 * (xx + zz),
                2.0 * (yz - wx), 2.0 * (xz - wy), 2.0 * (yz + wx), 1.0 - 2.0 * (xx + yy));
}

//! Rotation matrices reaching every branch of a matrix-to-quaternion conversion: trace > 0, each
//! diagonal entry largest, half turns (trace = -1), exact quarter turns, ties, and, in the special
//! families, matrices that are no rotation at all.
CMP_BUILDER inline gp_Mat rotmat(cmp::In& in)
{
  double q[4];
  const int aKind = in.pick(7);
  switch (aKind)
  {
  case 0:
  case 1:
  case 2:
  case 3:
  {
    // kind k: component k (x, y, z, w) dominates
    q[0] = in.ordinary();
    q[1] = in.ordinary();
    q[2] = in.ordinary();
    q[3] = in.ordinary();
    q[aKind] = (q[aKind] < 0 ? -1.0 : 1.0) * (25.0 + std::fabs(q[aKind]));
    break;
  }
  case 4:
  {
    // half turn about a unit axis, sometimes a tie such as (1, 1, 0)
    double aX, aY, aZ;
    in.unit(aX, aY, aZ);
    if (!(std::fabs(aX) <= 1.0 && std::fabs(aY) <= 1.0 && std::fabs(aZ) <= 1.0))
    {
      aX = 0.0;
      aY = 0.0;
      aZ = 1.0;
    }
    q[0] = aX;
    q[1] = aY;
    q[2] = aZ;
    q[3] = 0.0;
    break;
  }
  case 5:
  {
    // multiples of a quarter turn about a coordinate axis
    static const double kHalfRoot = 0.70710678118654757;
    const double aC[4] = {1.0, kHalfRoot, 0.0, -kHalfRoot};
    const double aS[4] = {0.0, kHalfRoot, 1.0, kHalfRoot};
    const int aTurn = in.pick(4);
    q[0] = q[1] = q[2] = 0.0;
    q[in.pick(3)] = aS[aTurn];
    q[3] = aC[aTurn];
    break;
  }
  default:
  {
    if (in.mode() == cmp::Mode::Special || in.mode() == cmp::Mode::Mixed)
    {
      double a[9];
      for (int i = 0; i < 9; ++i)
      {
        a[i] = in.real();
      }
      return gp_Mat(a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8]);
    }
    q[0] = in.ordinary();
    q[1] = in.ordinary();
    q[2] = in.ordinary();
    q[3] = in.ordinary();
    break;
  }
  }
  const double aLen = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(aLen > 0.0))
  {
    return gp_Mat(1, 0, 0, 0, 1, 0, 0, 0, 1);
  }
  return matrixOfQuaternion(q[0] / aLen, q[1] / aLen, q[2] / aLen, q[3] / aLen);
}

//! General matrices: nine draws, rotations, singular ones (dependent rows), diagonal ones.
CMP_BUILDER inline gp_Mat mat(cmp::In& in)
{
  switch (in.pick(6))
  {
  case 0:
    return rotmat(in);
  case 1:
  {
    const double a = in.real(), b = in.real(), c = in.real();
    const double k = in.real(), l = in.real();
    const double d = in.real(), e = in.real(), f = in.real();
    // rows: (a, b, c), k * (a, b, c), (d, e, f): singular
    return gp_Mat(a, b, c, k * a, k * b, k * c, d * l, e, f);
  }
  case 2:
  {
    const double a = in.real(), b = in.real(), c = in.real();
    return gp_Mat(a, 0.0, 0.0, 0.0, b, 0.0, 0.0, 0.0, c);
  }
  default:
  {
    const double a11 = in.real(), a12 = in.real(), a13 = in.real();
    const double a21 = in.real(), a22 = in.real(), a23 = in.real();
    const double a31 = in.real(), a32 = in.real(), a33 = in.real();
    return gp_Mat(a11, a12, a13, a21, a22, a23, a31, a32, a33);
  }
  }
}

//! Quaternions: unit ones of every dominant component, raw draws, the zero and identity quaternions,
//! axis-angle ones with special angles.
CMP_BUILDER inline gp_Quaternion quat(cmp::In& in)
{
  switch (in.pick(6))
  {
  case 0:
  {
    const double x = in.real(), y = in.real(), z = in.real(), w = in.real();
    return gp_Quaternion(x, y, z, w);
  }
  case 1:
  {
    if (in.pick(2) == 0)
    {
      return gp_Quaternion(0.0, 0.0, 0.0, 0.0);
    }
    return gp_Quaternion();
  }
  case 2:
  {
    double aX, aY, aZ;
    in.randomUnit(aX, aY, aZ);
    const double anAngle = in.angle();
    const double aS = std::sin(0.5 * anAngle);
    return gp_Quaternion(aX * aS, aY * aS, aZ * aS, std::cos(0.5 * anAngle));
  }
  default:
  {
    double q[4];
    for (int i = 0; i < 4; ++i)
    {
      q[i] = in.ordinary();
    }
    const int aBig = in.pick(4);
    q[aBig] *= 8.0;
    const double aLen = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    return gp_Quaternion(q[0] / aLen, q[1] / aLen, q[2] / aLen, q[3] / aLen);
  }
  }
}

CMP_BUILDER inline gp_Ax1 ax1(cmp::In& in)
{
  const gp_Pnt aP = pnt(in);
  const gp_Dir aD = dir(in);
  return gp_Ax1(aP, aD);
}

//! Right-handed frames: from a main direction alone, or with an X direction (which throws
//! Standard_ConstructionError when parallel to the main one, on both sides).
CMP_BUILDER inline gp_Ax2 ax2(cmp::In& in)
{
  const gp_Pnt aP = pnt(in);
  const gp_Dir aN = dir(in);
  if (in.pick(3) == 0)
  {
    return gp_Ax2(aP, aN);
  }
  const gp_Dir aX = dir(in);
  return gp_Ax2(aP, aN, aX);
}

//! Frames of either handedness.
CMP_BUILDER inline gp_Ax3 ax3(cmp::In& in)
{
  const gp_Pnt aP = pnt(in);
  const gp_Dir aN = dir(in);
  gp_Ax3 aFrame;
  if (in.pick(3) == 0)
  {
    aFrame = gp_Ax3(aP, aN);
  }
  else
  {
    const gp_Dir aX = dir(in);
    aFrame = gp_Ax3(aP, aN, aX);
  }
  if (in.pick(3) == 0)
  {
    aFrame.ZReverse();
  }
  return aFrame;
}

//! An int drawn for an enumeration, made a value the enumeration can hold. C++ gives an enumeration without a
//! fixed underlying type only the values of its smallest bit-field (gp_TrsfForm, enumerators 0..8: 0..15;
//! gp_EulerSequence, 0..25: 0..31); casting anything beyond (-1, 100, INT_MIN) is undefined behaviour in OCCT as
//! in the clone, and UBSan reports the first load. Such a draw becomes one of the values no enumerator names,
//! theFirstUnnamed..theLast, so the cases still pass values outside the enumerators; the others are unchanged.
inline int withinEnumRange(int theValue, int theFirstUnnamed, int theLast)
{
  if (theValue >= 0 && theValue <= theLast)
  {
    return theValue;
  }
  const unsigned int aSpan = static_cast<unsigned int>(theLast - theFirstUnnamed + 1);
  return theFirstUnnamed + static_cast<int>(static_cast<unsigned int>(theValue) % aSpan);
}

//! A gp_TrsfForm from an int draw (in.form(), a table of values outside the enumerators): see withinEnumRange.
inline gp_TrsfForm trsfForm(int theValue) { return static_cast<gp_TrsfForm>(withinEnumRange(theValue, 9, 15)); }

//! Transformations of every form, built through their setters; some setters throw on bad draws
//! (a null scale, say), on both sides.
CMP_BUILDER inline gp_Trsf trsf(cmp::In& in)
{
  gp_Trsf aT;
  switch (in.pick(11))
  {
  case 0:
    break;
  case 1:
    aT.SetTranslation(vec(in));
    break;
  case 2:
  {
    const gp_Ax1 anAxis = ax1(in);
    aT.SetRotation(anAxis, in.angle());
    break;
  }
  case 3:
  {
    const gp_Pnt aP = pnt(in);
    aT.SetScale(aP, in.real());
    break;
  }
  case 4:
    aT.SetMirror(pnt(in));
    break;
  case 5:
    aT.SetMirror(ax1(in));
    break;
  case 6:
    aT.SetMirror(ax2(in));
    break;
  case 7:
  {
    const gp_Ax3 aFrom = ax3(in);
    const gp_Ax3 aTo = ax3(in);
    aT.SetTransformation(aFrom, aTo);
    break;
  }
  case 8:
    aT.SetRotation(quat(in));
    break;
  case 9:
  {
    double a[12];
    for (int i = 0; i < 12; ++i)
    {
      a[i] = in.real();
    }
    aT.SetValues(a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8], a[9], a[10], a[11]);
    break;
  }
  default:
  {
    const gp_Ax1 anAxis = ax1(in);
    aT.SetRotation(anAxis, in.angle());
    gp_Trsf aScale;
    const gp_Pnt aP = pnt(in);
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
    aT.SetTranslationPart(vec(in));
    break;
  case 2:
    aT.SetForm(trsfForm(in.form()));
    break;
  default:
    break;
  }
  return aT;
}

//! A gp_EulerSequence from in.seq(): the 26 enumerators mostly, sometimes 26..31 (see withinEnumRange).
CMP_BUILDER inline gp_EulerSequence seq(cmp::In& in)
{
  return static_cast<gp_EulerSequence>(withinEnumRange(in.seq(), 26, 31));
}

CMP_HARNESS_NOINLINE inline void emit(cmp::Out& out, const gp_XYZ& theV)
{
  out.put(theV.X());
  out.put(theV.Y());
  out.put(theV.Z());
}
CMP_HARNESS_NOINLINE inline void emit(cmp::Out& out, const gp_Vec& theV) { emit(out, theV.XYZ()); }
CMP_HARNESS_NOINLINE inline void emit(cmp::Out& out, const gp_Dir& theV) { emit(out, theV.XYZ()); }
CMP_HARNESS_NOINLINE inline void emit(cmp::Out& out, const gp_Pnt& theV) { emit(out, theV.XYZ()); }
CMP_HARNESS_NOINLINE inline void emit(cmp::Out& out, const gp_Mat& theM)
{
  for (int i = 1; i <= 3; ++i)
  {
    for (int j = 1; j <= 3; ++j)
    {
      out.put(theM.Value(i, j));
    }
  }
}
CMP_HARNESS_NOINLINE inline void emit(cmp::Out& out, const gp_Quaternion& theQ)
{
  out.put(theQ.X());
  out.put(theQ.Y());
  out.put(theQ.Z());
  out.put(theQ.W());
}
CMP_HARNESS_NOINLINE inline void emit(cmp::Out& out, const gp_Ax1& theA)
{
  emit(out, theA.Location());
  emit(out, theA.Direction());
}
CMP_HARNESS_NOINLINE inline void emit(cmp::Out& out, const gp_Ax2& theA)
{
  emit(out, theA.Location());
  emit(out, theA.Direction());
  emit(out, theA.XDirection());
  emit(out, theA.YDirection());
}
CMP_HARNESS_NOINLINE inline void emit(cmp::Out& out, const gp_Ax3& theA)
{
  emit(out, theA.Location());
  emit(out, theA.Direction());
  emit(out, theA.XDirection());
  emit(out, theA.YDirection());
  out.put(theA.Direct());
}
CMP_HARNESS_NOINLINE inline void emit(cmp::Out& out, const gp_Trsf& theT)
{
  out.put(static_cast<int>(theT.Form()));
  out.put(theT.ScaleFactor());
  emit(out, theT.HVectorialPart());
  emit(out, theT.TranslationPart());
}
CMP_HARNESS_NOINLINE inline void emit(cmp::Out& out, double theValue) { out.put(theValue); }
CMP_HARNESS_NOINLINE inline void emit(cmp::Out& out, bool theValue) { out.put(theValue); }
CMP_HARNESS_NOINLINE inline void emit(cmp::Out& out, int theValue) { out.put(theValue); }

} // namespace CMP_SIDE_NS

#endif
