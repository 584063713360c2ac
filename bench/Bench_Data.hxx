// TKMath-lite benchmarks: the gp objects the cases of one side work on (OCCT's or the clone's), built
// once per side from the side-neutral raw numbers of Bench_Inputs.hxx, so that both sides see the very
// same values. A gp case file includes this header, then holds its cases between BENCH_NAMESPACE_BEGIN
// and BENCH_NAMESPACE_END (Bench_Side.hxx).
#ifndef TKMathLite_Bench_Data_hxx
#define TKMathLite_Bench_Data_hxx

#include <Standard_SStream.hxx>
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>
#include <gp_Dir.hxx>
#include <gp_Mat.hxx>
#include <gp_Pnt.hxx>
#include <gp_Quaternion.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>
#include <gp_XYZ.hxx>

#include <string>

#include "Bench_Side.hxx"

BENCH_NAMESPACE_BEGIN

//! This side's objects, built once from the shared raw numbers.
struct Data
{
  gp_Quaternion quat[kInputCount];
  gp_Quaternion quat2[kInputCount];
  gp_Quaternion rawQuat[kInputCount]; //!< not unit length (scaled by 0.5 .. 2)
  gp_Mat rot[kInputCount];
  gp_Mat mat[kInputCount];
  gp_XYZ xyz[kInputCount];
  gp_Vec vec[kInputCount];
  gp_Vec vec2[kInputCount];
  gp_Vec vec3[kInputCount];
  gp_Dir dir[kInputCount];
  gp_Dir dir2[kInputCount];
  gp_Pnt pnt[kInputCount];
  gp_Pnt pnt2[kInputCount];
  gp_Ax1 ax1[kInputCount];
  gp_Ax2 ax2[kInputCount];
  gp_Ax3 ax3[kInputCount];
  gp_Ax3 ax3b[kInputCount];
  gp_Trsf trsf[kInputCount]; //!< every fourth one of each form: rotation, compound, scale, compound with scale
  gp_Trsf trsf2[kInputCount];
  double angle[kInputCount];
  double angle2[kInputCount];
  double angle3[kInputCount];
  double param[kInputCount];
  double scale[kInputCount];
  int power[kInputCount];
  // The coverage cases' inputs.
  int index[kInputCount];                //!< 1, 2, 3, 1, ...
  gp_XYZ xyzNear[kInputCount];           //!< xyz moved by 0, 1e-13, 3e-8, 3e-7: IsEqual at 1e-7 true for three of four
  gp_Vec vecNear[kInputCount];           //!< the same against vec3: IsEqual at 1e-7, 1e-12 rad true for two of four
  gp_Ax1 ax1Near[kInputCount];           //!< coaxial with ax1 (at 1e-12 rad, 1e-7) for two of four
  gp_Trsf driftTrsf[kInputCount];        //!< composed rotations: their matrix is orthogonal up to rounding only
  double trsfValues[kInputCount][12];    //!< trsf's Value(1..3, 1..4), row by row
  Standard_SStream ax1Json[kInputCount]; //!< what DumpJson writes of ax1, and so on
  Standard_SStream ax2Json[kInputCount];
  Standard_SStream ax3Json[kInputCount];
  Standard_SStream dirJson[kInputCount];
  Standard_SStream pntJson[kInputCount];
  Standard_SStream trsfJson[kInputCount];
  Standard_SStream xyzJson[kInputCount];

  //! Built on first use, once per side.
  static const Data& get();
};

inline gp_Trsf mixedTrsf(const bench::RawInputs& theRaw, const std::size_t theI, const std::size_t theJ)
{
  const double* aQ = theRaw.quat[theJ];
  const double* aV = theRaw.vec[theJ];
  const double* aU = theRaw.unit[theJ];
  const double* aU2 = theRaw.unit2[theJ];
  const gp_Pnt aP(theRaw.vec2[theJ][0], theRaw.vec2[theJ][1], theRaw.vec2[theJ][2]);
  gp_Trsf aT;
  switch (theI % 4)
  {
  case 0:
    aT.SetRotation(gp_Ax1(aP, gp_Dir(aU[0], aU[1], aU[2])), theRaw.angle[theJ]);
    break;
  case 1:
    aT.SetTransformation(gp_Quaternion(aQ[0], aQ[1], aQ[2], aQ[3]), gp_Vec(aV[0], aV[1], aV[2]));
    break;
  case 2:
    aT.SetScale(aP, theRaw.scale[theJ]);
    break;
  default:
    aT.SetTransformation(gp_Ax3(aP, gp_Dir(aU[0], aU[1], aU[2]), gp_Dir(aU2[0], aU2[1], aU2[2])));
    aT.SetScaleFactor(theRaw.scale[theJ]);
    break;
  }
  return aT;
}

inline const Data& Data::get()
{
  static const Data* const aData = []()
  {
    const bench::RawInputs& aRaw = bench::rawInputs();
    Data* aD = new Data();
    for (std::size_t i = 0; i < kInputCount; ++i)
    {
      const std::size_t j = (i + 1) & kInputMask;
      const std::size_t k = (i + 2) & kInputMask;
      const double* aQ = aRaw.quat[i];
      const double* aQ2 = aRaw.quat2[i];
      aD->quat[i] = gp_Quaternion(aQ[0], aQ[1], aQ[2], aQ[3]);
      aD->quat2[i] = gp_Quaternion(aQ2[0], aQ2[1], aQ2[2], aQ2[3]);
      const double aS = aRaw.scale[i];
      aD->rawQuat[i] = gp_Quaternion(aQ[0] * aS, aQ[1] * aS, aQ[2] * aS, aQ[3] * aS);
      const double* aR = aRaw.rot[i];
      aD->rot[i] = gp_Mat(aR[0], aR[1], aR[2], aR[3], aR[4], aR[5], aR[6], aR[7], aR[8]);
      const double* aM = aRaw.mat[i];
      aD->mat[i] = gp_Mat(aM[0], aM[1], aM[2], aM[3], aM[4], aM[5], aM[6], aM[7], aM[8]);
      aD->xyz[i] = gp_XYZ(aRaw.vec3[i][0], aRaw.vec3[i][1], aRaw.vec3[i][2]);
      aD->vec[i] = gp_Vec(aRaw.vec[i][0], aRaw.vec[i][1], aRaw.vec[i][2]);
      aD->vec2[i] = gp_Vec(aRaw.vec2[i][0], aRaw.vec2[i][1], aRaw.vec2[i][2]);
      aD->vec3[i] = gp_Vec(aRaw.vec3[i][0], aRaw.vec3[i][1], aRaw.vec3[i][2]);
      aD->dir[i] = gp_Dir(aRaw.unit[i][0], aRaw.unit[i][1], aRaw.unit[i][2]);
      aD->dir2[i] = gp_Dir(aRaw.unit2[i][0], aRaw.unit2[i][1], aRaw.unit2[i][2]);
      aD->pnt[i] = gp_Pnt(aRaw.vec[i][0], aRaw.vec[i][1], aRaw.vec[i][2]);
      aD->pnt2[i] = gp_Pnt(aRaw.vec2[i][0], aRaw.vec2[i][1], aRaw.vec2[i][2]);
      aD->ax1[i] = gp_Ax1(aD->pnt2[i], aD->dir[i]);
      aD->ax2[i] = gp_Ax2(aD->pnt2[i], aD->dir[i], aD->dir2[i]);
      aD->ax3[i] = gp_Ax3(aD->pnt[i], aD->dir2[i], aD->dir[i]);
      aD->ax3b[i] = gp_Ax3(aD->pnt2[i], aD->dir[i], aD->dir2[i]);
      aD->trsf[i] = mixedTrsf(aRaw, i, i);
      aD->trsf2[i] = mixedTrsf(aRaw, i + 1, j);
      aD->angle[i] = aRaw.angle[i];
      aD->angle2[i] = 0.5 * aRaw.angle[j];
      aD->angle3[i] = aRaw.angle[k];
      aD->param[i] = aRaw.param[i];
      aD->scale[i] = aRaw.scale[i];
      aD->power[i] = aRaw.power[i];
      aD->index[i] = aRaw.index[i];
      aD->xyzNear[i] = gp_XYZ(aRaw.near[i][0], aRaw.near[i][1], aRaw.near[i][2]);
      aD->vecNear[i] = gp_Vec(aRaw.near[i][0], aRaw.near[i][1], aRaw.near[i][2]);
      aD->ax1Near[i] = gp_Ax1(gp_Pnt(aRaw.coaxLoc[i][0], aRaw.coaxLoc[i][1], aRaw.coaxLoc[i][2]),
                              gp_Dir(aRaw.coaxDir[i][0], aRaw.coaxDir[i][1], aRaw.coaxDir[i][2]));
      // SetValues orthogonalizes the matrix it is given, so a slightly non-orthogonal one can only come
      // from rounding, as in a caller accumulating rotations.
      gp_Trsf aDrift;
      aDrift.SetRotation(aD->quat[i]);
      for (std::size_t aStep = 1; aStep <= 8; ++aStep)
      {
        const double* aTurnQ = aRaw.quat2[(i + aStep) & kInputMask];
        gp_Trsf aTurn;
        aTurn.SetRotation(gp_Quaternion(aTurnQ[0], aTurnQ[1], aTurnQ[2], aTurnQ[3]));
        aDrift.Multiply(aTurn);
      }
      aD->driftTrsf[i] = aDrift;
      for (int aRow = 1; aRow <= 3; ++aRow)
      {
        for (int aCol = 1; aCol <= 4; ++aCol)
          aD->trsfValues[i][(aRow - 1) * 4 + aCol - 1] = aD->trsf[i].Value(aRow, aCol);
      }
      aD->ax1[i].DumpJson(aD->ax1Json[i]);
      aD->ax2[i].DumpJson(aD->ax2Json[i]);
      aD->ax3[i].DumpJson(aD->ax3Json[i]);
      aD->dir[i].DumpJson(aD->dirJson[i]);
      aD->pnt[i].DumpJson(aD->pntJson[i]);
      aD->trsf[i].DumpJson(aD->trsfJson[i]);
      aD->xyz[i].DumpJson(aD->xyzJson[i]);
    }
    return aD;
  }();
  return *aData;
}

//! The stream the DumpJson cases write into, one per side, emptied before each call with its buffer
//! kept: a case times the member, not the construction of a stream.
inline Standard_SStream& dumpStream()
{
  static Standard_SStream aStream;
  aStream.str(std::string());
  return aStream;
}

BENCH_NAMESPACE_END

#endif
