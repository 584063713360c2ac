// Sample generation + per-sample admissible interval of p (doubles p with p/sqrt(2t) == y).
#pragma once
#include "common.h"
struct Sample
{
  double t, plo, phi;
};
// x>=0 samples only (t = 1 - x); the negative half is checked in verify.cpp
static std::vector<Sample> make_samples(uint64_t seed, int nlog, int nuni, double umin = 0.0, double umax = 1.0)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<Sample> S;
  for (int i = 0; i < nlog + nuni; i++)
  {
    double x;
    if (i < nlog)
    {
      double lt = -53 * std::log(2.0) * U(rng);
      x = 1.0 - std::exp(lt);
    }
    else
    {
      double t = umin + (umax - umin) * U(rng);
      x = 1.0 - t;
    }
    if (x < 0)
      continue;
    double t = 1.0 - x;
    if (!(t >= DBL_MIN))
      continue;
    double y = ACosApprox(x);
    double s = std::sqrt(2.0 * t);
    double p0 = y * s;
    // walk to find the full set of p with p/s == y (division is monotone in p)
    double lo = p0, hi = p0;
    int guard = 0;
    while (lo / s != y && guard < 64)
    {
      lo = (lo / s < y) ? ulpstep(lo, 1) : ulpstep(lo, -1);
      guard++;
    }
    if (lo / s != y)
    {
      fprintf(stderr, "no p for t=%a\n", t);
      continue;
    }
    hi = lo;
    while (ulpstep(lo, -1) / s == y)
      lo = ulpstep(lo, -1);
    while (ulpstep(hi, 1) / s == y)
      hi = ulpstep(hi, 1);
    S.push_back({t, lo, hi});
  }
  return S;
}
static inline long count_bad(const std::vector<Sample>& S, const double c[6], long stop = 1L << 62)
{
  long bad = 0;
  for (const auto& s : S)
  {
    double p = horner(s.t, c);
    if (p < s.plo || p > s.phi)
    {
      if (++bad >= stop)
        return bad;
    }
  }
  return bad;
}
