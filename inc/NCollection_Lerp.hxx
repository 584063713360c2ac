// TKMath-lite: NCollection_Lerp, linear interpolation between two values of any type with + and scalar *.
#ifndef TKMathLite_NCollection_Lerp_hxx
#define TKMathLite_NCollection_Lerp_hxx

#include "Standard_Macro.hxx"

TKMATHLITE_NS_BEGIN

//! Interpolates between a start and an end value: (1 - t) * start + t * end with t a double, in T's own
//! operators (T needs a default constructor, assignment, operator+ and double * T). No clamping: t outside
//! [0, 1] extrapolates, a NaN t gives what T's arithmetic makes of it.
template <class T> class NCollection_Lerp
{
public:
  //! The value at theT between theStart and theEnd, through a temporary interpolator.
  static T Interpolate(const T& theStart, const T& theEnd, double theT)
  {
    T aResult;
    NCollection_Lerp aLerp(theStart, theEnd);
    aLerp.Interpolate(theT, aResult);
    return aResult;
  }

public:
  //! Both ends value-initialised (zero for arithmetic types).
  NCollection_Lerp() : myStart(), myEnd() {}

  //! Interpolator between theStart and theEnd.
  NCollection_Lerp(const T& theStart, const T& theEnd) { Init(theStart, theEnd); }

  //! Sets both ends.
  void Init(const T& theStart, const T& theEnd)
  {
    myStart = theStart;
    myEnd = theEnd;
  }

  //! theResult = (1 - theT) * start + theT * end, as one expression (for theT = 0 and 1 the ends only when
  //! T's arithmetic gives them back exactly).
  void Interpolate(double theT, T& theResult) const { theResult = (1.0 - theT) * myStart + theT * myEnd; }

private:
  T myStart;
  T myEnd;
};

TKMATHLITE_NS_END

#endif
