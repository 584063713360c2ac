// TKMath-lite benchmarks: the gp_GTrsf, curve and surface objects the "3d" cases of one side work on, built
// once per side from the side-neutral raw numbers of Bench_Inputs.hxx (and Data's axes and transformations,
// themselves built from them), so that both sides see the very same values.
#ifndef TKMathLite_Bench_Data3d_hxx
#define TKMathLite_Bench_Data3d_hxx

#include <TColStd_Array1OfReal.hxx>
#include <gp_Circ.hxx>
#include <gp_Cone.hxx>
#include <gp_Cylinder.hxx>
#include <gp_Elips.hxx>
#include <gp_GTrsf.hxx>
#include <gp_Hypr.hxx>
#include <gp_Lin.hxx>
#include <gp_Parab.hxx>
#include <gp_Pln.hxx>
#include <gp_Sphere.hxx>
#include <gp_Torus.hxx>

#include "Bench_Data.hxx"

BENCH_NAMESPACE_BEGIN

//! This side's 3D elementary objects, built once from the shared raw numbers.
struct Data3d
{
  //! By index modulo 4: a rotation, a compound transformation, a scaling (Data's trsf, of the same forms)
  //! and an affinity with a general (non-orthogonal) matrix, of form gp_Other.
  gp_GTrsf gtrsf[kInputCount];
  gp_GTrsf gtrsf2[kInputCount]; //!< the same forms, shifted by one index: every pair of forms meets
  gp_Lin lin[kInputCount];
  gp_Lin lin2[kInputCount]; //!< skew to lin, except every fourth one: parallel to it, elsewhere
  gp_Circ circ[kInputCount];
  gp_Elips elips[kInputCount];
  gp_Hypr hypr[kInputCount];
  gp_Parab parab[kInputCount];
  gp_Pln pln[kInputCount];
  gp_Cylinder cylinder[kInputCount];
  gp_Cone cone[kInputCount];
  gp_Sphere sphere[kInputCount];
  gp_Torus torus[kInputCount];
  // Data's arguments, copied here so that a case reads them as its other inputs.
  gp_Pnt pnt[kInputCount];
  gp_Dir dir[kInputCount];
  gp_Ax1 ax1[kInputCount];
  gp_Ax2 ax2[kInputCount];
  gp_XYZ xyz[kInputCount];
  int power[kInputCount];
  double plane[kInputCount][4]; //!< the A, B, C, D of a plane A x + B y + C z + D = 0, A, B, C in [-10, 10]

  //! Built on first use, once per side.
  static const Data3d& get();
};

//! The transformation of form index theI % 4 (see Data3d::gtrsf) from Data's objects of index theJ.
inline gp_GTrsf mixedGTrsf(const Data& theData, const std::size_t theI, const std::size_t theJ)
{
  if (theI % 4 == 3)
    return gp_GTrsf(theData.mat[theJ], theData.xyz[theJ]);
  return gp_GTrsf(theData.trsf[theJ]);
}

inline const Data3d& Data3d::get()
{
  static const Data3d* const aData3d = []()
  {
    const bench::RawInputs& aRaw = bench::rawInputs();
    const Data& aD = Data::get();
    Data3d* anOut = new Data3d();
    for (std::size_t i = 0; i < kInputCount; ++i)
    {
      const std::size_t j = (i + 1) & kInputMask;
      // The trsf of index j has the form of index j modulo 4: shifting i by one shifts the form too.
      anOut->gtrsf[i] = mixedGTrsf(aD, i, i);
      anOut->gtrsf2[i] = mixedGTrsf(aD, j, j);
      anOut->lin[i] = gp_Lin(aD.ax1[i]);
      anOut->lin2[i] = i % 4 == 0 ? gp_Lin(aD.pnt[j], aD.dir[i]) : gp_Lin(aD.ax1[j]);
      // Sizes from the scale in [0.5, 2] and the parameter in [0, 1]: major radius in [1, 4], minor below it.
      const double aMajor = 2.0 * aRaw.scale[i];
      const double aMinor = aMajor * (0.2 + 0.6 * aRaw.param[i]);
      anOut->circ[i] = gp_Circ(aD.ax2[i], aMajor);
      anOut->elips[i] = gp_Elips(aD.ax2[i], aMajor, aMinor);
      anOut->hypr[i] = gp_Hypr(aD.ax2[i], aMajor, aMinor);
      anOut->parab[i] = gp_Parab(aD.ax2[i], aMinor);
      anOut->pln[i] = gp_Pln(aD.ax3[i]);
      anOut->cylinder[i] = gp_Cylinder(aD.ax3[i], aMajor);
      // A semi-angle in [0.1, 1.3] rad, well inside (0, pi/2).
      anOut->cone[i] = gp_Cone(aD.ax3[i], 0.1 + 1.2 * aRaw.param[i], aMinor);
      anOut->sphere[i] = gp_Sphere(aD.ax3[i], aMajor);
      anOut->torus[i] = gp_Torus(aD.ax3[i], aMajor, aMinor);
      anOut->pnt[i] = aD.pnt[i];
      anOut->dir[i] = aD.dir[i];
      anOut->ax1[i] = aD.ax1[i];
      anOut->ax2[i] = aD.ax2[i];
      anOut->xyz[i] = aD.xyz[i];
      anOut->power[i] = aD.power[i];
      for (int c = 0; c < 3; ++c)
        anOut->plane[i][c] = aRaw.vec3[i][c];
      anOut->plane[i][3] = aRaw.vec2[i][0];
    }
    return anOut;
  }();
  return *aData3d;
}

//! The array gp_Torus::Coefficients fills, one per side, allocated once: a case times the member, not
//! the allocation of an array.
inline TColStd_Array1OfReal& torusCoefficients()
{
  static TColStd_Array1OfReal anArray(1, 35);
  return anArray;
}

BENCH_NAMESPACE_END

#endif
