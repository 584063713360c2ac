// TKMath-lite: gp_QuaternionSLerp, constant-angular-speed blending of two rotations along the great arc.
#ifndef TKMathLite_gp_QuaternionSLerp_hxx
#define TKMathLite_gp_QuaternionSLerp_hxx

#include "gp_Quaternion.hxx"

TKMATHLITE_NS_BEGIN

//! Interpolates along the great arc between two unit quaternions, taking the shorter way round.
//! The cosine of the arc is capped below 1 so that nearly equal ends do not divide by zero; as a
//! consequence results for close ends are not exactly of unit length.
class gp_QuaternionSLerp
{
public:
  //! The rotation at parameter theT (0 gives theQStart, 1 theQEnd) between the normalized ends.
  static gp_Quaternion Interpolate(const gp_Quaternion& theQStart, const gp_Quaternion& theQEnd, Standard_Real theT)
  {
    gp_Quaternion aResult;
    gp_QuaternionSLerp aTool(theQStart, theQEnd);
    aTool.Interpolate(theT, aResult);
    return aResult;
  }

public:
  //! A tool with no ends yet: call Init or InitFromUnit before Interpolate.
  gp_QuaternionSLerp() {}

  //! A tool interpolating between theQStart and theQEnd (normalized first).
  gp_QuaternionSLerp(const gp_Quaternion& theQStart, const gp_Quaternion& theQEnd) { Init(theQStart, theQEnd); }

  //! Sets the ends, normalizing both (a zero quaternion becomes the identity).
  void Init(const gp_Quaternion& theQStart, const gp_Quaternion& theQEnd)
  {
    InitFromUnit(theQStart.Normalized(), theQEnd.Normalized());
  }

  //! Sets the ends, taken as already unit; theQEnd is negated when that makes the arc shorter.
  //! The cosine is capped, so ends of any length are accepted; NaN ends give NaN results.
  void InitFromUnit(const gp_Quaternion& theQStart, const gp_Quaternion& theQEnd)
  {
    // Cap on the cosine of the arc: keeps sin(omega) away from zero for nearly equal ends.
    const Standard_Real aMaxCos = 0.9999;
    myQStart = theQStart;
    myQEnd = theQEnd;
    Standard_Real aCos = myQStart.Dot(myQEnd);
    if (aCos < 0.0)
    {
      aCos = -aCos;
      myQEnd = -myQEnd;
    }
    if (aCos > aMaxCos)
    {
      aCos = aMaxCos;
    }
    myOmega = ACos(aCos);
    const Standard_Real anInvSin = 1.0 / Sin(myOmega);
    myQStart.Scale(anInvSin);
    myQEnd.Scale(anInvSin);
  }

  //! Stores in theResultQ the rotation at parameter theT (0 gives the start, 1 the end).
  void Interpolate(Standard_Real theT, gp_Quaternion& theResultQ) const
  {
    theResultQ = myQStart * Sin((1.0 - theT) * myOmega) + myQEnd * Sin(theT * myOmega);
  }

private:
  gp_Quaternion myQStart; //!< start, divided by sin(omega)
  gp_Quaternion myQEnd;   //!< end on the short side, divided by sin(omega)
  Standard_Real myOmega;  //!< the arc angle between the ends, in radians
};

TKMATHLITE_NS_END

#endif
