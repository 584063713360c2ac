// TKMath-lite comparison suite: the input draws, side-neutral and deterministic.
//
// Both sides construct an In from the same seed and case index and call the same draws in the same
// order (the case text is the same), so they see the same numbers. Nothing here touches a gp type.
#ifndef TKMathLite_Compare_Input_hxx
#define TKMathLite_Compare_Input_hxx

#include <cfloat>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace cmp
{

//! Input families, chosen by the case index so that every case sees every family in turn.
enum class Mode
{
  Ordinary, //!< uniform values in [-10, 10]
  Wide,     //!< magnitudes from 1e-300 to 1e300, either sign
  Special,  //!< the special values table: +-0, denormals, +-inf, NaN, DBL_MIN, DBL_MAX, +-1, ...
  Mixed,    //!< each draw from any of the families
  Ties      //!< small integers and halves, so that equal components and exact zeros are common
};

//! One case's source of numbers.
class In
{
public:
  In(std::uint64_t theSeed, int theCaseIndex)
      : myState(theSeed ^ (0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(theCaseIndex + 1))),
        myCase(theCaseIndex)
  {
    next();
    next();
  }

  int caseIndex() const { return myCase; }

  //! The family of this case: 5 in 10 ordinary, then one each of wide, special, mixed, ties.
  Mode mode() const
  {
    switch (myCase % 10)
    {
      case 5: return Mode::Wide;
      case 6: return Mode::Special;
      case 7: return Mode::Mixed;
      case 8: return Mode::Ties;
      default: return Mode::Ordinary;
    }
  }

  //! 64 random bits (splitmix64).
  std::uint64_t next()
  {
    myState += 0x9E3779B97F4A7C15ULL;
    std::uint64_t aZ = myState;
    aZ = (aZ ^ (aZ >> 30)) * 0xBF58476D1CE4E5B9ULL;
    aZ = (aZ ^ (aZ >> 27)) * 0x94D049BB133111EBULL;
    return aZ ^ (aZ >> 31);
  }

  //! Uniform integer in [0, theCount).
  int pick(int theCount) { return static_cast<int>(next() % static_cast<std::uint64_t>(theCount)); }
  bool flag() { return (next() & 1) != 0; }
  //! Uniform in [0, 1).
  double unitInterval() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }

  double ordinary() { return -10.0 + 20.0 * unitInterval(); }

  double wide()
  {
    const double anExp = -300.0 + 600.0 * unitInterval();
    const double aValue = std::pow(10.0, anExp) * (1.0 + unitInterval());
    return flag() ? -aValue : aValue;
  }

  double special()
  {
    static const double kTable[] = {0.0,
                                    -0.0,
                                    1.0,
                                    -1.0,
                                    0.5,
                                    -0.5,
                                    2.0,
                                    std::numeric_limits<double>::infinity(),
                                    -std::numeric_limits<double>::infinity(),
                                    std::numeric_limits<double>::quiet_NaN(),
                                    -std::numeric_limits<double>::quiet_NaN(),
                                    DBL_MIN,
                                    -DBL_MIN,
                                    DBL_MAX,
                                    -DBL_MAX,
                                    4.9406564584124654e-324,
                                    -4.9406564584124654e-324,
                                    1e-310,
                                    -2.5e-315,
                                    DBL_EPSILON,
                                    16.0 * DBL_EPSILON,
                                    1.0 + DBL_EPSILON,
                                    1.0 - DBL_EPSILON / 2.0,
                                    -1.0 - DBL_EPSILON,
                                    1e-300,
                                    1e300,
                                    -1e300,
                                    1e-162,
                                    1e154,
                                    M_PI,
                                    M_PI_2,
                                    -M_PI_2,
                                    0.70710678118654757,
                                    0.70710678118655};
    return kTable[pick(static_cast<int>(sizeof(kTable) / sizeof(kTable[0])))];
  }

  //! Small integers and halves: exact zeros, equal components, exact parallels.
  double tie()
  {
    static const double kTable[] = {0.0, 1.0, -1.0, 2.0, -2.0, 0.5, -0.5, 3.0, -0.0, 1.0, 0.0, 1.0};
    return kTable[pick(static_cast<int>(sizeof(kTable) / sizeof(kTable[0])))];
  }

  //! A double from this case's family.
  double real()
  {
    switch (mode())
    {
      case Mode::Wide: return pick(4) == 0 ? ordinary() : wide();
      case Mode::Special: return pick(3) == 0 ? ordinary() : special();
      case Mode::Mixed: return any();
      case Mode::Ties: return tie();
      default: return ordinary();
    }
  }

  //! A double from any family.
  double any()
  {
    switch (pick(4))
    {
      case 0: return wide();
      case 1: return special();
      case 2: return tie();
      default: return ordinary();
    }
  }

  //! Angles: ordinary ones, multiples of pi/2 and a hair beside them, and specials.
  double angle()
  {
    const Mode aMode = mode();
    if (aMode == Mode::Special || aMode == Mode::Mixed)
    {
      if (pick(2) == 0)
      {
        return special();
      }
    }
    if (aMode == Mode::Wide && pick(2) == 0)
    {
      return wide();
    }
    if (aMode == Mode::Ties || pick(4) == 0)
    {
      const double aBase = M_PI_2 * static_cast<double>(pick(9) - 4);
      switch (pick(4))
      {
        case 0: return aBase;
        case 1: return std::nextafter(aBase, 100.0);
        case 2: return std::nextafter(aBase, -100.0);
        default: return aBase + (flag() ? 1e-9 : -1e-9);
      }
    }
    return -7.0 + 14.0 * unitInterval();
  }

  //! An index: 1, 2, 3 mostly; also 0, 4, -1, INT_MIN, INT_MAX, 5.
  int index()
  {
    static const int kOdd[] = {0, 4, -1, INT_MIN, INT_MAX, 5, -3};
    if (pick(4) == 0)
    {
      return kOdd[pick(static_cast<int>(sizeof(kOdd) / sizeof(kOdd[0])))];
    }
    return 1 + pick(3);
  }

  //! An exponent for Power: -6..6 mostly; also INT_MIN, INT_MAX and large ones.
  int integer()
  {
    static const int kOdd[] = {INT_MIN, INT_MAX, INT_MIN + 1, 1000, -1000, 31, -32};
    if (pick(10) == 0)
    {
      return kOdd[pick(static_cast<int>(sizeof(kOdd) / sizeof(kOdd[0])))];
    }
    return pick(13) - 6;
  }

  //! A gp_EulerSequence value: the 26 enumerators mostly, sometimes one outside them.
  int seq()
  {
    static const int kOutside[] = {-1, 26, 27, 100, INT_MIN, INT_MAX};
    if (pick(8) == 0)
    {
      return kOutside[pick(static_cast<int>(sizeof(kOutside) / sizeof(kOutside[0])))];
    }
    return pick(26);
  }

  //! A gp_TrsfForm value: the 8 enumerators mostly, sometimes one outside them.
  int form()
  {
    static const int kOutside[] = {-1, 8, 9, 100};
    if (pick(8) == 0)
    {
      return kOutside[pick(static_cast<int>(sizeof(kOutside) / sizeof(kOutside[0])))];
    }
    return pick(8);
  }

  //! A unit vector (or, in special families, sometimes not): random, axis-aligned, nearly
  //! axis-aligned, diagonal ties, and raw draws.
  void unit(double& theX, double& theY, double& theZ)
  {
    const Mode aMode = mode();
    int aKind = pick(6);
    if ((aMode == Mode::Special || aMode == Mode::Mixed || aMode == Mode::Wide) && pick(3) == 0)
    {
      aKind = 6;
    }
    switch (aKind)
    {
      case 0:
      case 1: {
        randomUnit(theX, theY, theZ);
        return;
      }
      case 2: {
        axis(theX, theY, theZ);
        return;
      }
      case 3: {
        axis(theX, theY, theZ);
        const double aHair = (flag() ? 1.0 : -1.0) * (pick(2) == 0 ? 1e-9 : 1e-17);
        double* aParts[3] = {&theX, &theY, &theZ};
        *aParts[pick(3)] += aHair;
        normalise(theX, theY, theZ);
        return;
      }
      case 4: {
        theX = tie();
        theY = tie();
        theZ = tie();
        if (theX == 0.0 && theY == 0.0 && theZ == 0.0)
        {
          theZ = 1.0;
        }
        normalise(theX, theY, theZ);
        return;
      }
      case 5: {
        randomUnit(theX, theY, theZ);
        const double aScale = pick(2) == 0 ? 1e-200 : 1e200;
        theX *= aScale;
        theY *= aScale;
        theZ *= aScale;
        return;
      }
      default: {
        theX = any();
        theY = any();
        theZ = any();
        return;
      }
    }
  }

  //! A uniformly distributed unit vector.
  void randomUnit(double& theX, double& theY, double& theZ)
  {
    for (;;)
    {
      theX = 2.0 * unitInterval() - 1.0;
      theY = 2.0 * unitInterval() - 1.0;
      theZ = 2.0 * unitInterval() - 1.0;
      const double aSq = theX * theX + theY * theY + theZ * theZ;
      if (aSq > 1e-4 && aSq <= 1.0)
      {
        normalise(theX, theY, theZ);
        return;
      }
    }
  }

  //! One of the six signed coordinate axes.
  void axis(double& theX, double& theY, double& theZ)
  {
    theX = theY = theZ = 0.0;
    const double aSign = flag() ? 1.0 : -1.0;
    switch (pick(3))
    {
      case 0: theX = aSign; break;
      case 1: theY = aSign; break;
      default: theZ = aSign; break;
    }
  }

  static void normalise(double& theX, double& theY, double& theZ)
  {
    const double aLen = std::sqrt(theX * theX + theY * theY + theZ * theZ);
    theX /= aLen;
    theY /= aLen;
    theZ /= aLen;
  }

private:
  std::uint64_t myState;
  int myCase;
};

} // namespace cmp

#endif
