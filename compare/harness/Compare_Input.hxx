// TKMath-lite comparison suite: the input draws, side-neutral and deterministic.
//
// Both sides construct an In from the same seed and case index and call the same draws in the same
// order (the case text is the same), so they see the same numbers. Nothing here touches a gp type.
//
// Two sources: splitmix64 from a seed (the suite), or a byte buffer (the fuzzer, fuzz/compare/). In the
// byte mode every draw reads the next bytes (zeros once the buffer is used up), and the draws of doubles
// and integers return the raw bytes part of the time, so that any bit pattern can reach a member.
#ifndef TKMathLite_Compare_Input_hxx
#define TKMathLite_Compare_Input_hxx

#include <cfloat>
#include <climits>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

// The draws and the emitters are kept out of line (GCC, clang): whether the compiler inlines them into a case
// depends on the whole translation unit (GCC's inline-unit-growth budget and the order in which it spends it),
// and the two sides' units differ outside gp (OCCT's exception classes carry their RTTI machinery inline).
// Inlined differently, they change how the member's inline code around them is vectorised and which products
// are fused on FMA targets; out of line, the member under test compiles in the same surroundings on both sides.
#if defined(__GNUC__)
#define CMP_HARNESS_NOINLINE __attribute__((noinline))
#else
#define CMP_HARNESS_NOINLINE
#endif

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
      : myState(theSeed ^ (0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(theCaseIndex + 1))), myCase(theCaseIndex)
  {
    next();
    next();
  }

  //! Byte mode: the draws come from theData[0, theSize) in order, then zeros. theData must outlive this.
  In(const std::uint8_t* theData, std::size_t theSize, int theCaseIndex)
      : myState(0), myCase(theCaseIndex), myBytes(theData), mySize(theSize)
  {
  }

  //! True in the byte mode.
  bool fromBytes() const { return myBytes != nullptr; }
  //! Bytes read so far in the byte mode (past the end counts too: those read as zeros).
  std::size_t bytesUsed() const { return myPos; }

  int caseIndex() const { return myCase; }

  //! The family of this case: 5 in 10 ordinary, then one each of wide, special, mixed, ties.
  Mode mode() const
  {
    switch (myCase % 10)
    {
    case 5:
      return Mode::Wide;
    case 6:
      return Mode::Special;
    case 7:
      return Mode::Mixed;
    case 8:
      return Mode::Ties;
    default:
      return Mode::Ordinary;
    }
  }

  //! 64 random bits (splitmix64), or the next 8 bytes in the byte mode.
  CMP_HARNESS_NOINLINE std::uint64_t next()
  {
    if (myBytes != nullptr)
    {
      return takeBytes(8);
    }
    myState += 0x9E3779B97F4A7C15ULL;
    std::uint64_t aZ = myState;
    aZ = (aZ ^ (aZ >> 30)) * 0xBF58476D1CE4E5B9ULL;
    aZ = (aZ ^ (aZ >> 27)) * 0x94D049BB133111EBULL;
    return aZ ^ (aZ >> 31);
  }

  //! Uniform integer in [0, theCount).
  CMP_HARNESS_NOINLINE int pick(int theCount)
  {
    if (myBytes != nullptr)
    {
      // as few bytes as the count needs, so that a short fuzz input still makes many choices
      const int aWidth = theCount <= 256 ? 1 : (theCount <= 65536 ? 2 : 8);
      return static_cast<int>(takeBytes(aWidth) % static_cast<std::uint64_t>(theCount));
    }
    return static_cast<int>(next() % static_cast<std::uint64_t>(theCount));
  }
  CMP_HARNESS_NOINLINE bool flag() { return ((myBytes != nullptr ? takeBytes(1) : next()) & 1) != 0; }
  //! Uniform in [0, 1).
  CMP_HARNESS_NOINLINE double unitInterval() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }

  CMP_HARNESS_NOINLINE double ordinary() { return -10.0 + 20.0 * unitInterval(); }

  CMP_HARNESS_NOINLINE double wide()
  {
    const double anExp = -300.0 + 600.0 * unitInterval();
    const double aValue = std::pow(10.0, anExp) * (1.0 + unitInterval());
    return flag() ? -aValue : aValue;
  }

  CMP_HARNESS_NOINLINE double special()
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
  CMP_HARNESS_NOINLINE double tie()
  {
    static const double kTable[] = {0.0, 1.0, -1.0, 2.0, -2.0, 0.5, -0.5, 3.0, -0.0, 1.0, 0.0, 1.0};
    return kTable[pick(static_cast<int>(sizeof(kTable) / sizeof(kTable[0])))];
  }

  //! A double from this case's family (in the byte mode, a raw 8-byte double one time in four).
  CMP_HARNESS_NOINLINE double real()
  {
    if (rawTurn())
    {
      return rawDouble();
    }
    switch (mode())
    {
    case Mode::Wide:
      return pick(4) == 0 ? ordinary() : wide();
    case Mode::Special:
      return pick(3) == 0 ? ordinary() : special();
    case Mode::Mixed:
      return any();
    case Mode::Ties:
      return tie();
    default:
      return ordinary();
    }
  }

  //! A double from any family (in the byte mode, a raw 8-byte double one time in four).
  CMP_HARNESS_NOINLINE double any()
  {
    if (rawTurn())
    {
      return rawDouble();
    }
    switch (pick(4))
    {
    case 0:
      return wide();
    case 1:
      return special();
    case 2:
      return tie();
    default:
      return ordinary();
    }
  }

  //! Angles: ordinary ones, multiples of pi/2 and a hair beside them, and specials.
  CMP_HARNESS_NOINLINE double angle()
  {
    if (rawTurn())
    {
      return rawDouble();
    }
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
      case 0:
        return aBase;
      case 1:
        return std::nextafter(aBase, 100.0);
      case 2:
        return std::nextafter(aBase, -100.0);
      default:
        return aBase + (flag() ? 1e-9 : -1e-9);
      }
    }
    return -7.0 + 14.0 * unitInterval();
  }

  //! An index: 1, 2, 3 mostly; also 0, 4, -1, INT_MIN, INT_MAX, 5.
  CMP_HARNESS_NOINLINE int index()
  {
    if (rawTurn())
    {
      return rawInt();
    }
    static const int kOdd[] = {0, 4, -1, INT_MIN, INT_MAX, 5, -3};
    if (pick(4) == 0)
    {
      return kOdd[pick(static_cast<int>(sizeof(kOdd) / sizeof(kOdd[0])))];
    }
    return 1 + pick(3);
  }

  //! An exponent for Power: -6..6 mostly; also INT_MIN, INT_MAX and large ones.
  CMP_HARNESS_NOINLINE int integer()
  {
    if (rawTurn())
    {
      return rawInt();
    }
    static const int kOdd[] = {INT_MIN, INT_MAX, INT_MIN + 1, 1000, -1000, 31, -32};
    if (pick(10) == 0)
    {
      return kOdd[pick(static_cast<int>(sizeof(kOdd) / sizeof(kOdd[0])))];
    }
    return pick(13) - 6;
  }

  //! A gp_EulerSequence value: the 26 enumerators mostly, sometimes one outside them.
  CMP_HARNESS_NOINLINE int seq()
  {
    if (rawTurn())
    {
      return rawInt();
    }
    static const int kOutside[] = {-1, 26, 27, 100, INT_MIN, INT_MAX};
    if (pick(8) == 0)
    {
      return kOutside[pick(static_cast<int>(sizeof(kOutside) / sizeof(kOutside[0])))];
    }
    return pick(26);
  }

  //! A gp_TrsfForm value: the 8 enumerators mostly, sometimes one outside them.
  CMP_HARNESS_NOINLINE int form()
  {
    if (rawTurn())
    {
      return rawInt();
    }
    static const int kOutside[] = {-1, 8, 9, 100};
    if (pick(8) == 0)
    {
      return kOutside[pick(static_cast<int>(sizeof(kOutside) / sizeof(kOutside[0])))];
    }
    return pick(8);
  }

  //! A unit vector (or, in special families, sometimes not): random, axis-aligned, nearly
  //! axis-aligned, diagonal ties, and raw draws.
  CMP_HARNESS_NOINLINE void unit(double& theX, double& theY, double& theZ)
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
    case 1:
    {
      randomUnit(theX, theY, theZ);
      return;
    }
    case 2:
    {
      axis(theX, theY, theZ);
      return;
    }
    case 3:
    {
      axis(theX, theY, theZ);
      const double aHair = (flag() ? 1.0 : -1.0) * (pick(2) == 0 ? 1e-9 : 1e-17);
      double* aParts[3] = {&theX, &theY, &theZ};
      *aParts[pick(3)] += aHair;
      normalise(theX, theY, theZ);
      return;
    }
    case 4:
    {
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
    case 5:
    {
      randomUnit(theX, theY, theZ);
      const double aScale = pick(2) == 0 ? 1e-200 : 1e200;
      theX *= aScale;
      theY *= aScale;
      theZ *= aScale;
      return;
    }
    default:
    {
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
    for (int aTry = 0;; ++aTry)
    {
      if (myBytes != nullptr && aTry == kByteModeTries)
      {
        // the bytes keep being rejected (zeros past the end do): settle on an axis
        theX = 0.0;
        theY = 0.0;
        theZ = 1.0;
        return;
      }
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
    case 0:
      theX = aSign;
      break;
    case 1:
      theY = aSign;
      break;
    default:
      theZ = aSign;
      break;
    }
  }

  static void normalise(double& theX, double& theY, double& theZ)
  {
    const double aLen = std::sqrt(theX * theX + theY * theY + theZ * theZ);
    theX /= aLen;
    theY /= aLen;
    theZ /= aLen;
  }

  //! Byte mode: the next theCount (1..8) bytes, little-endian; zeros past the end of the buffer.
  std::uint64_t takeBytes(int theCount)
  {
    std::uint64_t aValue = 0;
    for (int i = 0; i < theCount; ++i, ++myPos)
    {
      const std::uint64_t aByte = myPos < mySize ? myBytes[myPos] : 0;
      aValue |= aByte << (8 * i);
    }
    return aValue;
  }

private:
  //! Byte mode: attempts of randomUnit before it gives up on the bytes.
  static const int kByteModeTries = 4;

  //! Byte mode only: whether this draw returns raw bits (one byte decides, one time in four).
  bool rawTurn() { return myBytes != nullptr && (takeBytes(1) & 3) == 0; }

  double rawDouble()
  {
    const std::uint64_t aBits = takeBytes(8);
    double aValue = 0.0;
    std::memcpy(&aValue, &aBits, sizeof(aValue));
    return aValue;
  }

  int rawInt()
  {
    const std::uint32_t aBits = static_cast<std::uint32_t>(takeBytes(4));
    std::int32_t aValue = 0;
    std::memcpy(&aValue, &aBits, sizeof(aValue));
    return aValue;
  }

  std::uint64_t myState;
  int myCase;
  const std::uint8_t* myBytes = nullptr; //!< the byte mode's buffer; null in the PRNG mode
  std::size_t mySize = 0;
  std::size_t myPos = 0;
};

} // namespace cmp

#endif
