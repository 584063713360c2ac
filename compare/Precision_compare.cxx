// TKMath-lite comparison cases: Precision against OCCT 7.6.3, every static member.
#include "harness/Compare_Build.hxx"

#include <cmath>

#include <Precision.hxx>

CMP_SIDE_BEGIN

//! A value for the tests of infinity: draws of the family, and values at and beside 1e100.
CMP_BUILDER static double infinityProbe(cmp::In& in)
{
  switch (in.pick(6))
  {
  case 0:
    return (in.flag() ? 1.0 : -1.0) * 1e100;
  case 1:
    return (in.flag() ? 1.0 : -1.0) * std::nextafter(1e100, 0.0);
  case 2:
    return (in.flag() ? 1.0 : -1.0) * 2e100;
  default:
    return in.real();
  }
}

CMP_CASE_N(Precision, "Angular()", random, 10)
{
  (void)in;
  out.put(Precision::Angular());
}

CMP_CASE_N(Precision, "Confusion()", random, 10)
{
  (void)in;
  out.put(Precision::Confusion());
}

CMP_CASE_N(Precision, "SquareConfusion()", random, 10)
{
  (void)in;
  out.put(Precision::SquareConfusion());
}

CMP_CASE_N(Precision, "Intersection()", random, 10)
{
  (void)in;
  out.put(Precision::Intersection());
}

CMP_CASE_N(Precision, "Approximation()", random, 10)
{
  (void)in;
  out.put(Precision::Approximation());
}

CMP_CASE(Precision, "Parametric(Standard_Real, Standard_Real)", random)
{
  const double aP = in.real();
  const double aT = in.real();
  out.put(Precision::Parametric(aP, aT));
}

CMP_CASE(Precision, "PConfusion(Standard_Real)", random) { out.put(Precision::PConfusion(in.real())); }

CMP_CASE_N(Precision, "SquarePConfusion()", random, 10)
{
  (void)in;
  out.put(Precision::SquarePConfusion());
}

CMP_CASE(Precision, "PIntersection(Standard_Real)", random) { out.put(Precision::PIntersection(in.real())); }

CMP_CASE(Precision, "PApproximation(Standard_Real)", random) { out.put(Precision::PApproximation(in.real())); }

CMP_CASE(Precision, "Parametric(Standard_Real)", random) { out.put(Precision::Parametric(in.real())); }

CMP_CASE_N(Precision, "PConfusion()", random, 10)
{
  (void)in;
  out.put(Precision::PConfusion());
}

CMP_CASE_N(Precision, "PIntersection()", random, 10)
{
  (void)in;
  out.put(Precision::PIntersection());
}

CMP_CASE_N(Precision, "PApproximation()", random, 10)
{
  (void)in;
  out.put(Precision::PApproximation());
}

CMP_CASE(Precision, "IsInfinite(Standard_Real)", random) { out.put(Precision::IsInfinite(infinityProbe(in))); }

CMP_CASE(Precision, "IsPositiveInfinite(Standard_Real)", random)
{
  out.put(Precision::IsPositiveInfinite(infinityProbe(in)));
}

CMP_CASE(Precision, "IsNegativeInfinite(Standard_Real)", random)
{
  out.put(Precision::IsNegativeInfinite(infinityProbe(in)));
}

CMP_CASE_N(Precision, "Infinite()", random, 10)
{
  (void)in;
  out.put(Precision::Infinite());
}

CMP_SIDE_END
