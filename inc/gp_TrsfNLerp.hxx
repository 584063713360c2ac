// TKMath-lite: gp_TrsfNLerp, the interpolation of gp_Trsf (NCollection_Lerp<gp_Trsf>): rotation by
// gp_QuaternionNLerp, translation and scale factor linearly, each on its own.
#ifndef TKMathLite_gp_TrsfNLerp_hxx
#define TKMathLite_gp_TrsfNLerp_hxx

#include "gp_Trsf.hxx"
#include "gp_QuaternionNLerp.hxx"
#include "NCollection_Lerp.hxx"
#include "Precision.hxx"

TKMATHLITE_NS_BEGIN

//! Interpolates between two transformations: at a parameter within Precision::Confusion() of 0 or of 1 the end
//! itself (form and all); elsewhere a new compound transformation from the quaternion interpolation of the two
//! rotation parts, the linear one of the translations and of the scale factors. No clamping: parameters outside
//! [0, 1] extrapolate (and NaN gives NaN parts); an interpolated scale within gp::Resolution() of 0 throws
//! Standard_ConstructionError, as gp_Trsf::SetScaleFactor does.
template <> class NCollection_Lerp<gp_Trsf>
{
public:
  //! Both ends the identity.
  NCollection_Lerp() {}

  //! Interpolator between theStart and theEnd.
  NCollection_Lerp(const gp_Trsf& theStart, const gp_Trsf& theEnd) { Init(theStart, theEnd); }

  //! Sets both ends, and splits each into translation, rotation (gp_Trsf::GetRotation) and scale factor.
  void Init(const gp_Trsf& theStart, const gp_Trsf& theEnd)
  {
    myTrsfStart = theStart;
    myTrsfEnd = theEnd;
    myLocLerp.Init(theStart.TranslationPart(), theEnd.TranslationPart());
    myRotLerp.Init(theStart.GetRotation(), theEnd.GetRotation());
    myScaleLerp.Init(theStart.ScaleFactor(), theEnd.ScaleFactor());
  }

  //! theResult at theT: a copy of an end near 0 or 1, else the rotation, the translation and the scale factor
  //! interpolated and set in that order on an identity gp_Trsf.
  void Interpolate(double theT, gp_Trsf& theResult) const
  {
    if (Abs(theT - 0.0) < Precision::Confusion())
    {
      theResult = myTrsfStart;
      return;
    }
    else if (Abs(theT - 1.0) < Precision::Confusion())
    {
      theResult = myTrsfEnd;
      return;
    }

    gp_XYZ aLoc;
    gp_Quaternion aRot;
    Standard_Real aScale = 1.0;
    myLocLerp.Interpolate(theT, aLoc);
    myRotLerp.Interpolate(theT, aRot);
    myScaleLerp.Interpolate(theT, aScale);
    theResult = gp_Trsf();
    theResult.SetRotation(aRot);
    theResult.SetTranslationPart(aLoc);
    theResult.SetScaleFactor(aScale);
  }

private:
  NCollection_Lerp<gp_XYZ> myLocLerp;
  NCollection_Lerp<Standard_Real> myScaleLerp;
  gp_QuaternionNLerp myRotLerp;
  gp_Trsf myTrsfStart;
  gp_Trsf myTrsfEnd;
};

typedef NCollection_Lerp<gp_Trsf> gp_TrsfNLerp;

TKMATHLITE_NS_END

#endif
