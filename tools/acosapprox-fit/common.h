// Shared helpers for the ACosApprox coefficient derivation.
#pragma once
#include <Standard_Real.hxx>
#include <cmath>
#include <cfloat>
#include <cstdint>
#include <cstring>
#include <cstdio>
#include <vector>
#include <random>

// Candidate model, evaluated exactly as observed: Horner in double, no FMA.
static inline double horner(double t, const double c[6])
{
  return c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))));
}
static inline double model(double x, const double c[6])
{
  if (x >= 0)
  {
    double t = 1.0 - x;
    if (t < DBL_MIN)
      return 0.0; // NaN falls through and propagates (as the library does)
    return horner(t, c) / std::sqrt(2.0 * t);
  }
  else
  {
    double t = 1.0 + x;
    if (t < DBL_MIN)
      return 0.0; // NaN falls through and propagates (as the library does)
    return M_PI - horner(t, c) / std::sqrt(2.0 * t);
  }
}
static inline uint64_t bits(double d)
{
  uint64_t u;
  memcpy(&u, &d, 8);
  return u;
}
static inline bool same(double a, double b) { return bits(a) == bits(b); }
// step a double by k ulps (k may be negative), through the integer representation
static inline double ulpstep(double d, long k)
{
  // map to monotone integer line
  int64_t i;
  memcpy(&i, &d, 8);
  if (i < 0)
    i = INT64_MIN - i; // negative doubles -> negative integers, monotone
  i += k;
  if (i < 0)
    i = INT64_MIN - i;
  double r;
  memcpy(&r, &i, 8);
  return r;
}
static inline long ulpdiff(double a, double b)
{ // b - a in ulps (monotone integer line)
  int64_t ia, ib;
  memcpy(&ia, &a, 8);
  memcpy(&ib, &b, 8);
  if (ia < 0)
    ia = INT64_MIN - ia;
  if (ib < 0)
    ib = INT64_MIN - ib;
  return (long)(ib - ia);
}
