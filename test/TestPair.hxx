// TKMath-lite unit tests: bit-exact assertions on plane coordinate pairs (gp_XY, gp_Vec2d, gp_Dir2d, gp_Pnt2d).
#ifndef TKMathLite_TestPair_hxx
#define TKMathLite_TestPair_hxx

#include "TestUlp.hxx"

namespace tkml_test
{
//! Success when theValue's X() and Y() are the given bits (-0 differs from +0, any NaN matches any NaN).
template <class ThePair> testing::AssertionResult samePair(const ThePair& theValue, double theX, double theY)
{
  const testing::AssertionResult aX = sameBits(theX, theValue.X());
  if (!aX)
  {
    return testing::AssertionFailure() << "X: " << aX.message();
  }
  const testing::AssertionResult aY = sameBits(theY, theValue.Y());
  if (!aY)
  {
    return testing::AssertionFailure() << "Y: " << aY.message();
  }
  return testing::AssertionSuccess();
}

//! Success when theValue's X() and Y() are within theTolerance of the given values (absolute: for results
//! of rounded sines and cosines, where a value meant to be 0 is a few units of 2^-53 instead).
template <class ThePair>
testing::AssertionResult nearPair(const ThePair& theValue, double theX, double theY, double theTolerance)
{
  if (!(std::fabs(theValue.X() - theX) <= theTolerance) || !(std::fabs(theValue.Y() - theY) <= theTolerance))
  {
    return testing::AssertionFailure() << "expected (" << hex(theX) << ", " << hex(theY) << "), got ("
                                       << hex(theValue.X()) << ", " << hex(theValue.Y()) << "), tolerance "
                                       << theTolerance;
  }
  return testing::AssertionSuccess();
}
} // namespace tkml_test

#endif
