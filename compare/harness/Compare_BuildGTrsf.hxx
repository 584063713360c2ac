// TKMath-lite comparison suite: builders and the emitter of gp_GTrsf, for the gp_GTrsf cases.
//
// Like Compare_Build.hxx, compiled once per side: the builders use only constructors and setters, so both
// sides build the same objects from the same draws. They cover every gp_TrsfForm (and stored values outside
// the enum) taken over from a gp_Trsf, and general maps built every way the class offers (the matrix
// constructor, both affinities, SetValue, SetVectorialPart, SetMat4, SetForm after them) with rotation,
// scaled-rotation, near-orthogonal, non-orthogonal, singular, negative-determinant and special-valued matrices.
#ifndef TKMathLite_Compare_BuildGTrsf_hxx
#define TKMathLite_Compare_BuildGTrsf_hxx

#include "harness/Compare_Build.hxx"

#include <cfloat>
#include <climits>
#include <cmath>
#include <iomanip>
#include <sstream>

#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_GTrsf.hxx>
#include <gp_Mat.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <gp_TrsfForm.hxx>
#include <gp_Vec.hxx>
#include <gp_XYZ.hxx>
#include <NCollection_Mat4.hxx>
#include <Standard_Failure.hxx>

namespace CMP_SIDE_NS
{

//! Number of kinds gtrsfOfKind() can build: 0..8 a gp_Trsf of that form, 9 a form outside the enum, 10..17
//! the general maps.
static const int kGTrsfKinds = 18;

//! Vectorial parts for the general maps: rotations, scaled rotations (negative scales give a negative
//! determinant), rotations a hair from orthogonal (inside and beyond SetForm's 1e-12), mirrors, general,
//! singular and diagonal matrices (mat() mixes in infinities, NaN, zeros and huge magnitudes).
CMP_BUILDER inline gp_Mat gtrsfMatrix(cmp::In& in)
{
  switch (in.pick(9))
  {
  case 0:
    return rotmat(in);
  case 1:
  {
    const gp_Mat aR = rotmat(in);
    const double aS = in.pick(3) == 0 ? in.real() : in.ordinary();
    return aR.Multiplied(aS);
  }
  case 2:
  {
    // one entry moved by 1e-13 .. 1e-11: A^T A - I then straddles SetForm's tolerance
    gp_Mat aR = rotmat(in);
    static const double kNudges[] = {1e-13, 4e-13, 1e-12, 3e-12, 1e-11, -2e-13, -6e-13};
    const int aRow = 1 + in.pick(3), aCol = 1 + in.pick(3);
    aR.SetValue(aRow, aCol, aR.Value(aRow, aCol) + kNudges[in.pick(7)]);
    return in.flag() ? aR.Multiplied(in.ordinary()) : aR;
  }
  case 3:
  {
    // a rotation with one row negated: orthogonal, determinant -1
    gp_Mat aR = rotmat(in);
    const int aRow = 1 + in.pick(3);
    for (int aCol = 1; aCol <= 3; ++aCol)
    {
      aR.SetValue(aRow, aCol, -aR.Value(aRow, aCol));
    }
    return aR;
  }
  case 4:
  {
    // a shear: determinant 1, not orthogonal
    gp_Mat aShear;
    aShear.SetIdentity();
    const int aRow = 1 + in.pick(3), aCol = 1 + in.pick(3);
    aShear.SetValue(aRow, aCol, in.ordinary());
    return aShear;
  }
  case 5:
  {
    // determinant just around gp::Resolution(): diagonal entries whose product is near DBL_MIN
    static const double kTiny[] = {DBL_MIN, DBL_MIN / 2, 2 * DBL_MIN, 0.0, -DBL_MIN, DBL_MIN * (1 + DBL_EPSILON)};
    const double aD = kTiny[in.pick(6)];
    return gp_Mat(aD, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, in.flag() ? 1.0 : -1.0);
  }
  default:
    return mat(in);
  }
}

//! A similarity of the given kind: 0..8 the gp_TrsfForm of the same value, 9 a stored form outside the enum.
CMP_BUILDER inline gp_Trsf similarityOfKind(cmp::In& in, const int theKind)
{
  gp_Trsf aT;
  switch (theKind)
  {
  case 0:
    break;
  case 1:
  {
    if (in.flag())
    {
      aT.SetRotation(quat(in));
    }
    else
    {
      const gp_Ax1 anAxis = ax1(in);
      aT.SetRotation(anAxis, in.angle());
    }
    break;
  }
  case 2:
    aT.SetTranslation(vec(in));
    break;
  case 3:
    aT.SetMirror(pnt(in));
    break;
  case 4:
    aT.SetMirror(ax1(in));
    break;
  case 5:
    aT.SetMirror(ax2(in));
    break;
  case 6:
  {
    const gp_Pnt aP = pnt(in);
    aT.SetScale(aP, in.pick(3) == 0 ? in.ordinary() : in.real());
    break;
  }
  case 7:
  {
    const gp_Ax3 aFrom = ax3(in);
    const gp_Ax3 aTo = ax3(in);
    aT.SetTransformation(aFrom, aTo);
    if (in.pick(3) == 0)
    {
      aT.SetScaleFactor(in.pick(2) == 0 ? in.ordinary() : in.real());
    }
    break;
  }
  case 8:
    aT = trsf(in);
    aT.SetForm(gp_Other);
    break;
  default:
  {
    static const int kOutside[] = {-1, 9, 12, 100};
    aT = trsf(in);
    aT.SetForm(trsfForm(kOutside[in.pick(4)]));
    break;
  }
  }
  return aT;
}

//! A general map of the given kind (0..kGTrsfKinds - 1, see kGTrsfKinds). Setters that throw in the middle
//! (SetForm on a singular matrix) are caught: the object keeps what they left, on both sides.
CMP_BUILDER inline gp_GTrsf gtrsfOfKind(cmp::In& in, const int theKind)
{
  if (theKind < 10)
  {
    const gp_Trsf aT = similarityOfKind(in, theKind);
    if (in.flag())
    {
      return gp_GTrsf(aT);
    }
    gp_GTrsf aG;
    aG.SetTrsf(aT);
    return aG;
  }
  gp_GTrsf aG;
  switch (theKind)
  {
  case 10:
  {
    const gp_Mat aM = gtrsfMatrix(in);
    aG = gp_GTrsf(aM, xyz(in));
    break;
  }
  case 11:
  {
    const gp_Ax1 anAxis = ax1(in);
    aG.SetAffinity(anAxis, in.pick(2) == 0 ? in.ordinary() : in.real());
    break;
  }
  case 12:
  {
    const gp_Ax2 aPlane = ax2(in);
    aG.SetAffinity(aPlane, in.pick(2) == 0 ? in.ordinary() : in.real());
    break;
  }
  case 13:
  {
    // entries set one by one over a similarity (its scale is folded into the matrix at the first one)
    aG = gp_GTrsf(similarityOfKind(in, in.pick(10)));
    const int aCount = 1 + in.pick(4);
    for (int i = 0; i < aCount; ++i)
    {
      const int aRow = 1 + in.pick(3), aCol = 1 + in.pick(4);
      aG.SetValue(aRow, aCol, in.pick(2) == 0 ? in.ordinary() : in.real());
    }
    break;
  }
  case 14:
  {
    aG = gp_GTrsf(similarityOfKind(in, in.pick(10)));
    aG.SetVectorialPart(gtrsfMatrix(in));
    if (in.flag())
    {
      aG.SetTranslationPart(xyz(in));
    }
    break;
  }
  case 15:
  {
    NCollection_Mat4<double> aMat;
    for (int i = 0; i < 16; ++i)
    {
      aMat.ChangeData()[i] = in.pick(2) == 0 ? in.ordinary() : in.real();
    }
    aG.SetMat4(aMat);
    break;
  }
  default:
  {
    // a general map re-tagged by SetForm: CompoundTrsf with scale 0 when orthogonal up to scale
    const gp_Mat aM = gtrsfMatrix(in);
    aG = gp_GTrsf(aM, xyz(in));
    try
    {
      aG.SetForm();
    }
    catch (const Standard_Failure&)
    {
    }
    break;
  }
  }
  return aG;
}

//! The map of the kind the case index selects (the cases walk through every kind in turn).
CMP_BUILDER inline gp_GTrsf gtrsfOfCase(cmp::In& in) { return gtrsfOfKind(in, in.caseIndex() % kGTrsfKinds); }

//! The second of a pair: its kind changes every kGTrsfKinds cases, so that gtrsfOfCase() then
//! pairedGTrsfOfCase() meet every pair of kinds.
CMP_BUILDER inline gp_GTrsf pairedGTrsfOfCase(cmp::In& in)
{
  return gtrsfOfKind(in, (in.caseIndex() / kGTrsfKinds) % kGTrsfKinds);
}

//! A map of any kind.
CMP_BUILDER inline gp_GTrsf anyGTrsf(cmp::In& in) { return gtrsfOfKind(in, in.pick(kGTrsfKinds)); }

//! The four parts: form, M, t, and the scale (through Trsf() where that is allowed, else as the JSON text
//! prints it at full precision: the only way the scale of a gp_Other map shows).
inline void emit(cmp::Out& out, const gp_GTrsf& theT)
{
  out.put(static_cast<int>(theT.Form()));
  emit(out, theT.VectorialPart());
  emit(out, theT.TranslationPart());
  if (theT.Form() != gp_Other)
  {
    out.put(theT.Trsf().ScaleFactor());
    return;
  }
  std::stringstream aText;
  aText << std::setprecision(17);
  theT.DumpJson(aText, 0);
  out.text(aText.str());
}

} // namespace CMP_SIDE_NS

#endif
