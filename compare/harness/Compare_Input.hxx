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
#include <vector>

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

// The builders: every harness function that turns draws into a member's inputs (it takes an In and no Out) is
// compiled on its own and, with GCC, without contraction. Inline in a case, the inputs would be computed with the
// case's contraction, which GCC decides after inlining with budgets taken over the whole translation unit: the
// two sides' units differ, so on FMA targets each side could fuse other products and pass the member different
// inputs. Compiled alike on both sides, the builders give both the same inputs; the members under test stay in the
// case, compiled as user code. (clang contracts within one expression only, the same on both sides.)
#if defined(__GNUC__) && !defined(__clang__)
#define CMP_BUILDER __attribute__((noinline, optimize("fp-contract=off")))
#elif defined(__clang__)
#define CMP_BUILDER __attribute__((noinline))
#else
#define CMP_BUILDER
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

//! One input draw of a call, as a draw log keeps it (cmp::describeDraw writes it out).
struct Draw
{
  enum class Kind
  {
    Real,    //!< values[0]
    Triple,  //!< values[0..2] (unit vectors, axes)
    Integer, //!< integer (pick, index, integer, seq, form)
    Flag,    //!< integer 0 or 1
    Bits     //!< bits (next)
  };
  const char* name = ""; //!< the draw: "real", "pick", "unit", ...
  Kind kind = Kind::Real;
  int count = 0; //!< pick's count (the draw is in [0, count)), else 0
  double values[3] = {0.0, 0.0, 0.0};
  long long integer = 0;
  std::uint64_t bits = 0;
};

//! One case's source of numbers.
class In
{
public:
  In(std::uint64_t theSeed, int theCaseIndex)
      : myState(theSeed ^ (0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(theCaseIndex + 1))), myCase(theCaseIndex)
  {
    drawNext();
    drawNext();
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

  //! The family of this case: 6 in 10 ordinary (indices 0-4 and 9 of every ten), one each of wide, special, mixed,
  //! ties.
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

  // The draws. Each public one below is one input of the call, noted in the draw log when one is attached
  // (recordDraws): the report prints them to reproduce a call. The draw* functions behind them do the work and
  // call each other, so a draw made inside another one (the pick inside real(), say) is not noted again.

  //! Attaches a log that every later draw appends to, in order; null detaches. Only the report's
  //! reproduction of a call attaches one.
  void recordDraws(std::vector<Draw>* theLog) { myLog = theLog; }

  //! 64 random bits (splitmix64), or the next 8 bytes in the byte mode.
  CMP_HARNESS_NOINLINE std::uint64_t next() { return noteBits("next", drawNext()); }
  //! Uniform integer in [0, theCount).
  CMP_HARNESS_NOINLINE int pick(int theCount) { return noteInt("pick", theCount, drawPick(theCount)); }
  CMP_HARNESS_NOINLINE bool flag() { return noteFlag(drawFlag()); }
  //! Uniform in [0, 1).
  CMP_HARNESS_NOINLINE double unitInterval() { return noteReal("unitInterval", drawUnitInterval()); }
  //! Uniform in [-10, 10].
  CMP_HARNESS_NOINLINE double ordinary() { return noteReal("ordinary", drawOrdinary()); }
  //! Magnitudes from 1e-300 to 1e300, either sign.
  CMP_HARNESS_NOINLINE double wide() { return noteReal("wide", drawWide()); }
  //! One of the special values: +-0, denormals, +-inf, NaN, DBL_MIN, DBL_MAX, 1 +- eps, pi/2, ...
  CMP_HARNESS_NOINLINE double special() { return noteReal("special", drawSpecial()); }
  //! Small integers and halves: exact zeros, equal components, exact parallels.
  CMP_HARNESS_NOINLINE double tie() { return noteReal("tie", drawTie()); }
  //! A double from this case's family (in the byte mode, a raw 8-byte double one time in four).
  CMP_HARNESS_NOINLINE double real() { return noteReal("real", drawReal()); }
  //! A double from any family (in the byte mode, a raw 8-byte double one time in four).
  CMP_HARNESS_NOINLINE double any() { return noteReal("any", drawAny()); }
  //! Angles: ordinary ones, multiples of pi/2 and a hair beside them, and specials.
  CMP_HARNESS_NOINLINE double angle() { return noteReal("angle", drawAngle()); }
  //! An index: 1, 2, 3 mostly; also 0, 4, -1, INT_MIN, INT_MAX, 5.
  CMP_HARNESS_NOINLINE int index() { return noteInt("index", 0, drawIndex()); }
  //! An exponent for Power: -6..6 mostly; also INT_MIN, INT_MAX and large ones.
  CMP_HARNESS_NOINLINE int integer() { return noteInt("integer", 0, drawInteger()); }
  //! A gp_EulerSequence value: the 26 enumerators mostly, sometimes one outside them.
  CMP_HARNESS_NOINLINE int seq() { return noteInt("seq", 0, drawSeq()); }
  //! A gp_TrsfForm value: the 9 enumerators (gp_Identity 0 .. gp_Other 8, each as often) mostly, sometimes one
  //! outside them.
  CMP_HARNESS_NOINLINE int form() { return noteInt("form", 0, drawForm()); }
  //! A unit vector (or, in special families, sometimes not): random, axis-aligned, nearly axis-aligned, diagonal
  //! ties, and raw draws.
  CMP_HARNESS_NOINLINE void unit(double& theX, double& theY, double& theZ)
  {
    drawUnit(theX, theY, theZ);
    noteTriple("unit", theX, theY, theZ);
  }
  //! A uniformly distributed unit vector.
  CMP_HARNESS_NOINLINE void randomUnit(double& theX, double& theY, double& theZ)
  {
    drawRandomUnit(theX, theY, theZ);
    noteTriple("randomUnit", theX, theY, theZ);
  }
  //! One of the six signed coordinate axes.
  CMP_HARNESS_NOINLINE void axis(double& theX, double& theY, double& theZ)
  {
    drawAxis(theX, theY, theZ);
    noteTriple("axis", theX, theY, theZ);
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
  std::uint64_t drawNext()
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

  int drawPick(int theCount)
  {
    if (myBytes != nullptr)
    {
      // as few bytes as the count needs, so that a short fuzz input still makes many choices
      const int aWidth = theCount <= 256 ? 1 : (theCount <= 65536 ? 2 : 8);
      return static_cast<int>(takeBytes(aWidth) % static_cast<std::uint64_t>(theCount));
    }
    return static_cast<int>(drawNext() % static_cast<std::uint64_t>(theCount));
  }
  bool drawFlag() { return ((myBytes != nullptr ? takeBytes(1) : drawNext()) & 1) != 0; }
  double drawUnitInterval() { return static_cast<double>(drawNext() >> 11) * (1.0 / 9007199254740992.0); }

  double drawOrdinary() { return -10.0 + 20.0 * drawUnitInterval(); }

  double drawWide()
  {
    const double anExp = -300.0 + 600.0 * drawUnitInterval();
    const double aValue = std::pow(10.0, anExp) * (1.0 + drawUnitInterval());
    return drawFlag() ? -aValue : aValue;
  }

  double drawSpecial()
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
    return kTable[drawPick(static_cast<int>(sizeof(kTable) / sizeof(kTable[0])))];
  }

  double drawTie()
  {
    static const double kTable[] = {0.0, 1.0, -1.0, 2.0, -2.0, 0.5, -0.5, 3.0, -0.0, 1.0, 0.0, 1.0};
    return kTable[drawPick(static_cast<int>(sizeof(kTable) / sizeof(kTable[0])))];
  }

  double drawReal()
  {
    if (rawTurn())
    {
      return rawDouble();
    }
    switch (mode())
    {
    case Mode::Wide:
      return drawPick(4) == 0 ? drawOrdinary() : drawWide();
    case Mode::Special:
      return drawPick(3) == 0 ? drawOrdinary() : drawSpecial();
    case Mode::Mixed:
      return drawAny();
    case Mode::Ties:
      return drawTie();
    default:
      return drawOrdinary();
    }
  }

  double drawAny()
  {
    if (rawTurn())
    {
      return rawDouble();
    }
    switch (drawPick(4))
    {
    case 0:
      return drawWide();
    case 1:
      return drawSpecial();
    case 2:
      return drawTie();
    default:
      return drawOrdinary();
    }
  }

  double drawAngle()
  {
    if (rawTurn())
    {
      return rawDouble();
    }
    const Mode aMode = mode();
    if (aMode == Mode::Special || aMode == Mode::Mixed)
    {
      if (drawPick(2) == 0)
      {
        return drawSpecial();
      }
    }
    if (aMode == Mode::Wide && drawPick(2) == 0)
    {
      return drawWide();
    }
    if (aMode == Mode::Ties || drawPick(4) == 0)
    {
      const double aBase = M_PI_2 * static_cast<double>(drawPick(9) - 4);
      switch (drawPick(4))
      {
      case 0:
        return aBase;
      case 1:
        return std::nextafter(aBase, 100.0);
      case 2:
        return std::nextafter(aBase, -100.0);
      default:
        return aBase + (drawFlag() ? 1e-9 : -1e-9);
      }
    }
    return -7.0 + 14.0 * drawUnitInterval();
  }

  int drawIndex()
  {
    if (rawTurn())
    {
      return rawInt();
    }
    static const int kOdd[] = {0, 4, -1, INT_MIN, INT_MAX, 5, -3};
    if (drawPick(4) == 0)
    {
      return kOdd[drawPick(static_cast<int>(sizeof(kOdd) / sizeof(kOdd[0])))];
    }
    return 1 + drawPick(3);
  }

  int drawInteger()
  {
    if (rawTurn())
    {
      return rawInt();
    }
    static const int kOdd[] = {INT_MIN, INT_MAX, INT_MIN + 1, 1000, -1000, 31, -32};
    if (drawPick(10) == 0)
    {
      return kOdd[drawPick(static_cast<int>(sizeof(kOdd) / sizeof(kOdd[0])))];
    }
    return drawPick(13) - 6;
  }

  int drawSeq()
  {
    if (rawTurn())
    {
      return rawInt();
    }
    static const int kOutside[] = {-1, 26, 27, 100, INT_MIN, INT_MAX};
    if (drawPick(8) == 0)
    {
      return kOutside[drawPick(static_cast<int>(sizeof(kOutside) / sizeof(kOutside[0])))];
    }
    return drawPick(26);
  }

  int drawForm()
  {
    if (rawTurn())
    {
      return rawInt();
    }
    static const int kOutside[] = {-1, 9, 10, 100};
    if (drawPick(8) == 0)
    {
      return kOutside[drawPick(static_cast<int>(sizeof(kOutside) / sizeof(kOutside[0])))];
    }
    return drawPick(kTrsfForms);
  }

  void drawUnit(double& theX, double& theY, double& theZ)
  {
    const Mode aMode = mode();
    int aKind = drawPick(6);
    if ((aMode == Mode::Special || aMode == Mode::Mixed || aMode == Mode::Wide) && drawPick(3) == 0)
    {
      aKind = 6;
    }
    switch (aKind)
    {
    case 0:
    case 1:
    {
      drawRandomUnit(theX, theY, theZ);
      return;
    }
    case 2:
    {
      drawAxis(theX, theY, theZ);
      return;
    }
    case 3:
    {
      drawAxis(theX, theY, theZ);
      const double aHair = (drawFlag() ? 1.0 : -1.0) * (drawPick(2) == 0 ? 1e-9 : 1e-17);
      double* aParts[3] = {&theX, &theY, &theZ};
      *aParts[drawPick(3)] += aHair;
      normalise(theX, theY, theZ);
      return;
    }
    case 4:
    {
      theX = drawTie();
      theY = drawTie();
      theZ = drawTie();
      if (theX == 0.0 && theY == 0.0 && theZ == 0.0)
      {
        theZ = 1.0;
      }
      normalise(theX, theY, theZ);
      return;
    }
    case 5:
    {
      drawRandomUnit(theX, theY, theZ);
      const double aScale = drawPick(2) == 0 ? 1e-200 : 1e200;
      theX *= aScale;
      theY *= aScale;
      theZ *= aScale;
      return;
    }
    default:
    {
      theX = drawAny();
      theY = drawAny();
      theZ = drawAny();
      return;
    }
    }
  }

  void drawRandomUnit(double& theX, double& theY, double& theZ)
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
      theX = 2.0 * drawUnitInterval() - 1.0;
      theY = 2.0 * drawUnitInterval() - 1.0;
      theZ = 2.0 * drawUnitInterval() - 1.0;
      const double aSq = theX * theX + theY * theY + theZ * theZ;
      if (aSq > 1e-4 && aSq <= 1.0)
      {
        normalise(theX, theY, theZ);
        return;
      }
    }
  }

  void drawAxis(double& theX, double& theY, double& theZ)
  {
    theX = theY = theZ = 0.0;
    const double aSign = drawFlag() ? 1.0 : -1.0;
    switch (drawPick(3))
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

  // Noting a draw: a test of the log pointer on the hot path, the rest out of line and cold, so that the draws
  // stay as small as they were for the compiler's inlining.
  double noteReal(const char* theName, double theValue)
  {
    if (myLog != nullptr)
    {
      appendDraw(theName, Draw::Kind::Real, 0, theValue, 0.0, 0.0, 0, 0);
    }
    return theValue;
  }

  void noteTriple(const char* theName, double theX, double theY, double theZ)
  {
    if (myLog != nullptr)
    {
      appendDraw(theName, Draw::Kind::Triple, 0, theX, theY, theZ, 0, 0);
    }
  }

  int noteInt(const char* theName, int theCount, int theValue)
  {
    if (myLog != nullptr)
    {
      appendDraw(theName, Draw::Kind::Integer, theCount, 0.0, 0.0, 0.0, theValue, 0);
    }
    return theValue;
  }

  bool noteFlag(bool theValue)
  {
    if (myLog != nullptr)
    {
      appendDraw("flag", Draw::Kind::Flag, 0, 0.0, 0.0, 0.0, theValue ? 1 : 0, 0);
    }
    return theValue;
  }

  std::uint64_t noteBits(const char* theName, std::uint64_t theValue)
  {
    if (myLog != nullptr)
    {
      appendDraw(theName, Draw::Kind::Bits, 0, 0.0, 0.0, 0.0, 0, theValue);
    }
    return theValue;
  }

  __attribute__((noinline, cold)) void appendDraw(const char* theName, Draw::Kind theKind, int theCount, double theX,
                                                  double theY, double theZ, long long theInteger, std::uint64_t theBits)
  {
    Draw aDraw;
    aDraw.name = theName;
    aDraw.kind = theKind;
    aDraw.count = theCount;
    aDraw.values[0] = theX;
    aDraw.values[1] = theY;
    aDraw.values[2] = theZ;
    aDraw.integer = theInteger;
    aDraw.bits = theBits;
    myLog->push_back(aDraw);
  }

  //! Enumerators of gp_TrsfForm: gp_Identity, gp_Rotation, gp_Translation, gp_PntMirror, gp_Ax1Mirror,
  //! gp_Ax2Mirror, gp_Scale, gp_CompoundTrsf, gp_Other (0..8).
  static const int kTrsfForms = 9;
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
  std::vector<Draw>* myLog = nullptr; //!< the draw log, when the report reproduces a call
};

} // namespace cmp

#endif
