// TKMath-lite: gp_QuaternionNLerp, linear interpolation between two rotations (not renormalized).
#ifndef TKMathLite_gp_QuaternionNLerp_hxx
#define TKMathLite_gp_QuaternionNLerp_hxx

#include "gp_Quaternion.hxx"

TKMATHLITE_NS_BEGIN

//! Interpolates component-wise along the chord between two unit quaternions, taking the shorter
//! way round. No renormalization: the chord midpoint can be as short as sqrt(2)/2, the ends are unit.
class gp_QuaternionNLerp
{
public:
  //! The blend at parameter theT (0 gives theQStart, 1 theQEnd) between the normalized ends.
  static gp_Quaternion Interpolate(const gp_Quaternion& theQStart, const gp_Quaternion& theQEnd, Standard_Real theT)
  {
    gp_Quaternion aResult;
    gp_QuaternionNLerp aTool(theQStart, theQEnd);
    aTool.Interpolate(theT, aResult);
    return aResult;
  }

public:
  //! A tool whose start and chord are both the identity, so Interpolate gives (0, 0, 0, 1 + theT)
  //! until Init or InitFromUnit is called.
  gp_QuaternionNLerp() {}

  //! A tool interpolating between theQStart and theQEnd (normalized first).
  gp_QuaternionNLerp(const gp_Quaternion& theQStart, const gp_Quaternion& theQEnd) { Init(theQStart, theQEnd); }

  //! Sets the ends, normalizing both (a zero quaternion becomes the identity).
  void Init(const gp_Quaternion& theQStart, const gp_Quaternion& theQEnd)
  {
    InitFromUnit(theQStart.Normalized(), theQEnd.Normalized());
  }

  //! Sets the ends, taken as already unit; theQEnd is negated when that makes the chord shorter.
  void InitFromUnit(const gp_Quaternion& theQStart, const gp_Quaternion& theQEnd)
  {
    myQStart = theQStart;
    myQEnd = theQEnd;
    if (myQStart.Dot(myQEnd) < 0.0)
    {
      myQEnd = -myQEnd;
    }
    myQEnd -= myQStart;
  }

  //! Stores in theResultQ the blend start + theT * (end - start).
  void Interpolate(Standard_Real theT, gp_Quaternion& theResultQ) const { theResultQ = myQStart + myQEnd * theT; }

private:
  gp_Quaternion myQStart; //!< the start
  gp_Quaternion myQEnd;   //!< the chord: end on the short side minus start
};

TKMATHLITE_NS_END

#endif
