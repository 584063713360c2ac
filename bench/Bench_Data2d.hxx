// TKMath-lite benchmarks: the 2D objects the cases of group "2d" work on (Bench_2dCore.cxx, Bench_2dCurves.cxx),
// built once per side from the side-neutral raw numbers of Bench_Inputs.hxx, so that OCCT's side and the clone's
// see the very same doubles. Kept apart from Bench_Data.hxx so that the 3D cases' inputs stay as they are.
#ifndef TKMathLite_Bench_Data2d_hxx
#define TKMathLite_Bench_Data2d_hxx

#include <Standard_SStream.hxx>
#include <gp_Ax22d.hxx>
#include <gp_Ax2d.hxx>
#include <gp_Circ2d.hxx>
#include <gp_Dir2d.hxx>
#include <gp_Elips2d.hxx>
#include <gp_GTrsf2d.hxx>
#include <gp_Hypr2d.hxx>
#include <gp_Lin2d.hxx>
#include <gp_Mat2d.hxx>
#include <gp_Parab2d.hxx>
#include <gp_Pnt2d.hxx>
#include <gp_Trsf2d.hxx>
#include <gp_Vec2d.hxx>
#include <gp_XY.hxx>

#include <cmath>

#include "Bench_Data.hxx" // dumpStream(), the one stream per side the DumpJson cases write into
#include "Bench_Side.hxx"

BENCH_NAMESPACE_BEGIN

//! How many gp_Trsf2d forms mixedTrsf2d cycles through.
const std::size_t kTrsf2dForms = 8;

//! This side's 2D objects, built once from the shared raw numbers.
struct Inputs2d
{
  gp_XY xy[kInputCount];
  gp_XY xy2[kInputCount];
  gp_XY xyNear[kInputCount]; //!< xy2 moved by 0, 1e-13, 3e-8, 3e-7: IsEqual at 1e-7 true for three of four
  gp_Mat2d mat[kInputCount]; //!< entries in [-10, 10]
  gp_Vec2d vec[kInputCount];
  gp_Vec2d vec2[kInputCount];
  gp_Vec2d vecNear[kInputCount]; //!< the same as xyNear, against vec2
  gp_Dir2d dir[kInputCount];
  gp_Dir2d dir2[kInputCount];
  gp_Pnt2d pnt[kInputCount];
  gp_Pnt2d pnt2[kInputCount];
  gp_Ax2d ax[kInputCount];
  gp_Ax2d ax2[kInputCount];
  gp_Ax2d axNear[kInputCount];        //!< coaxial with ax (at 1e-12 rad, 1e-7) for two of four
  gp_Ax22d ax22[kInputCount];         //!< direct and indirect in turn
  gp_Trsf2d trsf[kInputCount];        //!< the forms of mixedTrsf2d by index modulo 8
  gp_Trsf2d trsf2[kInputCount];       //!< the same forms by (index / 8) modulo 8: with trsf, every pair of forms
  gp_Trsf2d driftTrsf[kInputCount];   //!< composed rotations: their matrix is orthogonal up to rounding only
  double trsfValues[kInputCount][6];  //!< trsf's Value(1..2, 1..3), row by row
  gp_GTrsf2d gtrsf[kInputCount];      //!< an affinity (form gp_Other) for even indices, trsf[i / 2] for odd ones
  gp_GTrsf2d gtrsf2[kInputCount];     //!< the same by (index / 2) modulo 2: with gtrsf, every pair
  gp_GTrsf2d gtrsfOrtho[kInputCount]; //!< trsf as a gp_GTrsf2d: Trsf2d() accepts it
  gp_Lin2d lin[kInputCount];
  gp_Circ2d circ[kInputCount];
  gp_Elips2d elips[kInputCount];
  gp_Hypr2d hypr[kInputCount];
  gp_Parab2d parab[kInputCount];
  double lineCoef[kInputCount][3]; //!< A, B, C of the line A x + B y + C = 0, entries in [-10, 10]
  double angle[kInputCount];
  double scale[kInputCount];
  double scaleFactor[kInputCount]; //!< 1, -1, then two of scale: every branch of gp_Trsf2d::SetScaleFactor
  int power[kInputCount];          //!< -3 .. 4 by (index / 8) modulo 8: with trsf, every form with every power
  int index[kInputCount];          //!< a row or column number: 1, 2, 1, ...
  bool sense[kInputCount];         //!< true, false, ...

  //! Built on first use, once per side.
  static const Inputs2d& get();
};

//! A gp_Trsf2d of the form theForm (modulo kTrsf2dForms) made from raw input theJ: rotation, compound,
//! scale, compound with scale, translation, point mirror, axis mirror, identity.
inline gp_Trsf2d mixedTrsf2d(const bench::RawInputs& theRaw, const std::size_t theForm, const std::size_t theJ)
{
  const gp_Pnt2d aP(theRaw.vec2[theJ][0], theRaw.vec2[theJ][1]);
  const gp_Pnt2d aQ(theRaw.vec3[theJ][0], theRaw.vec3[theJ][1]);
  const double anAngle = theRaw.angle[theJ];
  const gp_Dir2d aD(std::cos(anAngle), std::sin(anAngle));
  const gp_Dir2d aD2(theRaw.unit[theJ][0] + theRaw.unit[theJ][2], theRaw.unit[theJ][1] - theRaw.unit[theJ][2]);
  gp_Trsf2d aT;
  switch (theForm % kTrsf2dForms)
  {
  case 0:
    aT.SetRotation(aP, anAngle);
    break;
  case 1:
    aT.SetTransformation(gp_Ax2d(aP, aD), gp_Ax2d(aQ, aD2));
    break;
  case 2:
    aT.SetScale(aP, theRaw.scale[theJ]);
    break;
  case 3:
    aT.SetTransformation(gp_Ax2d(aQ, aD));
    aT.SetScaleFactor(theRaw.scale[theJ]);
    break;
  case 4:
    aT.SetTranslation(gp_Vec2d(aP.XY()));
    break;
  case 5:
    aT.SetMirror(aP);
    break;
  case 6:
    aT.SetMirror(gp_Ax2d(aQ, aD2));
    break;
  default:
    break;
  }
  return aT;
}

inline const Inputs2d& Inputs2d::get()
{
  static const Inputs2d* const anInputs = []()
  {
    const bench::RawInputs& aRaw = bench::rawInputs();
    Inputs2d* anIn = new Inputs2d();
    for (std::size_t i = 0; i < kInputCount; ++i)
    {
      const std::size_t j = (i + 1) & kInputMask;
      const double* aV = aRaw.vec[i];
      const double* aV2 = aRaw.vec2[i];
      const double* aV3 = aRaw.vec3[i];
      const double* aNear = aRaw.near[i];
      const double* aM = aRaw.mat[i];
      anIn->xy[i] = gp_XY(aV[0], aV[1]);
      anIn->xy2[i] = gp_XY(aV3[0], aV3[1]);
      anIn->xyNear[i] = gp_XY(aNear[0], aNear[1]);
      anIn->mat[i] = gp_Mat2d(gp_XY(aM[0], aM[2]), gp_XY(aM[1], aM[3]));
      anIn->vec[i] = gp_Vec2d(aV[0], aV[1]);
      anIn->vec2[i] = gp_Vec2d(aV3[0], aV3[1]);
      anIn->vecNear[i] = gp_Vec2d(aNear[0], aNear[1]);
      const double anAngle = aRaw.angle[i];
      const double anAngle2 = aRaw.angle[j];
      anIn->dir[i] = gp_Dir2d(std::cos(anAngle), std::sin(anAngle));
      anIn->dir2[i] = gp_Dir2d(std::cos(anAngle2 + 0.5), std::sin(anAngle2 + 0.5));
      anIn->pnt[i] = gp_Pnt2d(aV[0], aV[1]);
      anIn->pnt2[i] = gp_Pnt2d(aV2[0], aV2[1]);
      anIn->ax[i] = gp_Ax2d(anIn->pnt2[i], anIn->dir[i]);
      anIn->ax2[i] = gp_Ax2d(anIn->pnt[i], anIn->dir2[i]);
      // 0: the same line, located elsewhere along it; 1: the same, direction turned by 1e-14 rad (coaxial
      // at 1e-12); 2: moved 1e-5 off the line (not at 1e-7); 3: turned by 1e-3 rad (not at 1e-12).
      const double aDx = std::cos(anAngle), aDy = std::sin(anAngle);
      const double aShift = 10.0 * aRaw.param[i] - 5.0;
      double aLocX = aV2[0] + aShift * aDx, aLocY = aV2[1] + aShift * aDy;
      double aTurn = 0.0;
      switch (i % 4)
      {
      case 1:
        aTurn = 1e-14;
        break;
      case 2:
        aLocX = aV2[0] - 1e-5 * aDy;
        aLocY = aV2[1] + 1e-5 * aDx;
        break;
      case 3:
        aTurn = 1e-3;
        break;
      default:
        break;
      }
      anIn->axNear[i] = gp_Ax2d(gp_Pnt2d(aLocX, aLocY), gp_Dir2d(std::cos(anAngle + aTurn), std::sin(anAngle + aTurn)));
      anIn->ax22[i] = gp_Ax22d(anIn->pnt[i], anIn->dir2[i], i % 2 == 0);
      anIn->trsf[i] = mixedTrsf2d(aRaw, i, i);
      anIn->trsf2[i] = mixedTrsf2d(aRaw, i / kTrsf2dForms, j);
      // SetValues orthogonalizes the matrix it is given, so a slightly non-orthogonal one can only come
      // from rounding, as in a caller accumulating rotations.
      gp_Trsf2d aDrift;
      aDrift.SetRotation(anIn->pnt[i], anAngle);
      for (std::size_t aStep = 1; aStep <= 8; ++aStep)
      {
        const std::size_t k = (i + aStep) & kInputMask;
        gp_Trsf2d aTurnTrsf;
        aTurnTrsf.SetRotation(gp_Pnt2d(aRaw.vec2[k][0], aRaw.vec2[k][1]), aRaw.angle[k]);
        aDrift.Multiply(aTurnTrsf);
      }
      anIn->driftTrsf[i] = aDrift;
      for (int aRow = 1; aRow <= 2; ++aRow)
      {
        for (int aCol = 1; aCol <= 3; ++aCol)
          anIn->trsfValues[i][(aRow - 1) * 3 + aCol - 1] = anIn->trsf[i].Value(aRow, aCol);
      }
      anIn->scale[i] = aRaw.scale[i];
      anIn->scaleFactor[i] = i % 4 == 0 ? 1.0 : (i % 4 == 1 ? -1.0 : aRaw.scale[i]);
      anIn->power[i] = static_cast<int>((i / kTrsf2dForms) % 8) - 3;
      anIn->index[i] = static_cast<int>(i % 2) + 1;
      anIn->sense[i] = i % 2 == 0;
      anIn->angle[i] = anAngle;
      const double* aC = aRaw.vec3[j];
      anIn->lineCoef[i][0] = aC[0];
      anIn->lineCoef[i][1] = aC[1];
      anIn->lineCoef[i][2] = aC[2];
      const double aMajor = 3.0 + 5.0 * aRaw.param[i];
      const double aMinor = 0.5 + 2.0 * aRaw.param[j];
      anIn->lin[i] = gp_Lin2d(anIn->ax[i]);
      anIn->circ[i] = gp_Circ2d(anIn->ax22[i], aMajor);
      anIn->elips[i] = gp_Elips2d(anIn->ax22[i], aMajor, aMinor);
      anIn->hypr[i] = gp_Hypr2d(anIn->ax22[i], aMajor, aMinor);
      anIn->parab[i] = gp_Parab2d(anIn->ax22[i], aRaw.scale[i]);
    }
    // The gp_GTrsf2d inputs, once every trsf exists.
    for (std::size_t i = 0; i < kInputCount; ++i)
    {
      const std::size_t j = (i + 1) & kInputMask;
      gp_GTrsf2d anAffinity, anAffinity2;
      anAffinity.SetAffinity(anIn->ax2[i], anIn->scale[j]);
      anAffinity2.SetAffinity(anIn->ax[i], anIn->scale[i]);
      anIn->gtrsf[i] = i % 2 == 0 ? anAffinity : gp_GTrsf2d(anIn->trsf[i / 2]);
      anIn->gtrsf2[i] = (i / 2) % 2 == 0 ? anAffinity2 : gp_GTrsf2d(anIn->trsf2[i]);
      anIn->gtrsfOrtho[i] = gp_GTrsf2d(anIn->trsf[i]);
    }
    return anIn;
  }();
  return *anInputs;
}

BENCH_NAMESPACE_END

#endif
