// TKMath-lite: Precision, the package of default tolerances used by geometric algorithms.
#ifndef TKMathLite_Precision_hxx
#define TKMathLite_Precision_hxx

#include "Standard.hxx"
#include "Standard_Boolean.hxx"
#include "Standard_DefineAlloc.hxx"
// What OCCT's handle header (not part of this library) brings along.
#include "Standard_Address.hxx"
#include "Standard_Stream.hxx"
#include "Standard_Transient.hxx"
#include "Standard_Real.hxx"

TKMATHLITE_NS_BEGIN

//! Default tolerances: angular, linear (confusion), intersection, approximation, their parametric
//! counterparts and the value beyond which a real is treated as infinite. Everything is inline.
class Precision
{
public:
  DEFINE_STANDARD_ALLOC

  //! Angle below which two directions are taken as parallel (radians): 1e-12.
  static Standard_Real Angular() { return 1.e-12; }

  //! Distance below which two points are taken as the same: 1e-7.
  static Standard_Real Confusion() { return 1.e-7; }

  //! Confusion() squared, for comparing squared distances (one ulp below the literal 1e-14).
  static Standard_Real SquareConfusion() { return Confusion() * Confusion(); }

  //! Tolerance of intersection algorithms: a hundredth of Confusion().
  static Standard_Real Intersection() { return Confusion() * 0.01; }

  //! Tolerance of approximation algorithms: ten times Confusion().
  static Standard_Real Approximation() { return Confusion() * 10.0; }

  //! A 3D tolerance theP turned into a parametric one for a curve of speed theT: theP / theT.
  static Standard_Real Parametric(const Standard_Real theP, const Standard_Real theT) { return theP / theT; }

  //! Confusion() as a parametric tolerance for speed theT.
  static Standard_Real PConfusion(const Standard_Real theT) { return Parametric(Confusion(), theT); }

  //! PConfusion() squared.
  static Standard_Real SquarePConfusion() { return PConfusion() * PConfusion(); }

  //! Intersection() as a parametric tolerance for speed theT.
  static Standard_Real PIntersection(const Standard_Real theT) { return Parametric(Intersection(), theT); }

  //! Approximation() as a parametric tolerance for speed theT.
  static Standard_Real PApproximation(const Standard_Real theT) { return Parametric(Approximation(), theT); }

  //! theP as a parametric tolerance for the default speed of 100.
  static Standard_Real Parametric(const Standard_Real theP) { return Parametric(theP, 100.0); }

  //! Confusion() for the default speed of 100.
  static Standard_Real PConfusion() { return Parametric(Confusion()); }

  //! Intersection() for the default speed of 100.
  static Standard_Real PIntersection() { return Parametric(Intersection()); }

  //! Approximation() for the default speed of 100.
  static Standard_Real PApproximation() { return Parametric(Approximation()); }

  //! True when |theR| reaches half of Infinite() (1e100); false for NaN.
  static Standard_Boolean IsInfinite(const Standard_Real theR) { return Abs(theR) >= (0.5 * Precision::Infinite()); }

  //! True when theR is at least half of Infinite(); false for NaN.
  static Standard_Boolean IsPositiveInfinite(const Standard_Real theR) { return theR >= (0.5 * Precision::Infinite()); }

  //! True when theR is at most minus half of Infinite(); false for NaN.
  static Standard_Boolean IsNegativeInfinite(const Standard_Real theR)
  {
    return theR <= -(0.5 * Precision::Infinite());
  }

  //! The conventional "infinite" magnitude of modelling: 2e100.
  static Standard_Real Infinite() { return 2.e+100; }
};

TKMATHLITE_NS_END

#endif
