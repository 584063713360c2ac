// TKMath-lite: gp_GTrsf2d, an affine map of the plane (any 2x2 matrix and a translation).
#ifndef TKMathLite_gp_GTrsf2d_hxx
#define TKMathLite_gp_GTrsf2d_hxx

#include "gp_Ax2d.hxx"
#include "gp_Mat2d.hxx"
#include "gp_TrsfForm.hxx"
#include "gp_XY.hxx"
#include "Standard_ConstructionError.hxx"
#include "Standard_OutOfRange.hxx"

TKMATHLITE_NS_BEGIN

class gp_Trsf2d;
class gp_Mat2d;

//! The map p -> M * p + t of the plane for the form gp_Other (any matrix, the scale factor meaningless);
//! for the other forms, a gp_Trsf2d held as its parts, p -> s * (M * p) + t.
class gp_GTrsf2d
{
public:
  DEFINE_STANDARD_ALLOC

  //! The identity: form gp_Identity, M the identity, t = (0, 0), scale 1.
  gp_GTrsf2d()
  {
    myForm = gp_Identity;
    myMatrix.SetScale(1.0);
    myLoc.SetCoord(0.0, 0.0);
    myScale = 1.0;
  }

  //! The parts of theT, copied as they are.
  gp_GTrsf2d(const gp_Trsf2d& theT);

  //! The map p -> theM * p + theV, form gp_Other.
  gp_GTrsf2d(const gp_Mat2d& theM, const gp_XY& theV) : myMatrix(theM), myLoc(theV)
  {
    myForm = gp_Other;
    myScale = 0.0;
  }

  //! The affinity of ratio theRatio with axis theA: distances to the line theA are multiplied by theRatio
  //! (form gp_Other).
  Standard_EXPORT void SetAffinity(const gp_Ax2d& theA, const Standard_Real theRatio);

  //! Sets entry (theRow, theCol) of the 2x3 matrix (column 3 = translation) and makes the form gp_Other;
  //! throws Standard_OutOfRange outside rows 1..2, columns 1..3.
  void SetValue(const Standard_Integer theRow, const Standard_Integer theCol, const Standard_Real theValue);

  //! Replaces t by theCoord and adjusts the form (no test for a null translation).
  Standard_EXPORT void SetTranslationPart(const gp_XY& theCoord);

  //! Takes over the parts of theT.
  void SetTrsf2d(const gp_Trsf2d& theT);

  //! Replaces M by theMatrix; the form becomes gp_Other.
  void SetVectorialPart(const gp_Mat2d& theMatrix)
  {
    myMatrix = theMatrix;
    myForm = gp_Other;
    myScale = 0.0;
  }

  //! True when det M < 0; false for NaN.
  Standard_Boolean IsNegative() const { return myMatrix.Determinant() < 0.0; }

  //! True when |det M| <= gp::Resolution().
  Standard_Boolean IsSingular() const { return myMatrix.IsSingular(); }

  //! The form tag.
  gp_TrsfForm Form() const { return myForm; }

  //! t.
  const gp_XY& TranslationPart() const { return myLoc; }

  //! M itself (the scale factor of the non-gp_Other forms not applied).
  const gp_Mat2d& VectorialPart() const { return myMatrix; }

  //! Entry (theRow, theCol) of the 2x3 matrix: M's (times the scale factor, but for gp_Other) for
  //! theCol <= 2, t's for theCol = 3; throws Standard_OutOfRange outside rows 1..2, columns 1..3.
  Standard_Real Value(const Standard_Integer theRow, const Standard_Integer theCol) const;

  //! Same as Value.
  TKMATHLITE_CHECKED_INLINE Standard_Real operator()(const Standard_Integer theRow, const Standard_Integer theCol) const
  {
    return Value(theRow, theCol);
  }

  //! Replaces this by its inverse. gp_Other inverts M with no check (singular: inf and NaN); the other forms
  //! throw Standard_ConstructionError as Trsf2d() and gp_Trsf2d::Invert do.
  Standard_EXPORT void Invert();

  //! The inverse; throws as Invert.
  Standard_NODISCARD gp_GTrsf2d Inverted() const
  {
    gp_GTrsf2d anInverse = *this;
    anInverse.Invert();
    return anInverse;
  }

  //! The composition this o theT (theT applied first).
  Standard_NODISCARD gp_GTrsf2d Multiplied(const gp_GTrsf2d& theT) const
  {
    gp_GTrsf2d aResult = *this;
    aResult.Multiply(theT);
    return aResult;
  }

  Standard_NODISCARD gp_GTrsf2d operator*(const gp_GTrsf2d& theT) const { return Multiplied(theT); }

  //! Replaces this by this o theT; without a gp_Other on either side, through gp_Trsf2d (throws as Trsf2d()).
  Standard_EXPORT void Multiply(const gp_GTrsf2d& theT);

  void operator*=(const gp_GTrsf2d& theT) { Multiply(theT); }

  //! Replaces this by theT o this, as Multiply does otherwise.
  Standard_EXPORT void PreMultiply(const gp_GTrsf2d& theT);

  //! Replaces this by this composed theN times with itself: 0 gives the identity, a negative power inverts
  //! first. For the forms other than gp_Other, gp_Trsf2d::Power gets the original theN, and so inverts again.
  Standard_EXPORT void Power(const Standard_Integer theN);

  //! The power theN of this, as Power computes it.
  Standard_NODISCARD gp_GTrsf2d Powered(const Standard_Integer theN) const
  {
    gp_GTrsf2d aResult = *this;
    aResult.Power(theN);
    return aResult;
  }

  //! Applies the map to theCoord in place.
  void Transforms(gp_XY& theCoord) const;

  //! The image of theCoord.
  Standard_NODISCARD gp_XY Transformed(const gp_XY& theCoord) const
  {
    gp_XY anImage = theCoord;
    Transforms(anImage);
    return anImage;
  }

  //! Applies the map to the point (theX, theY) in place.
  void Transforms(Standard_Real& theX, Standard_Real& theY) const;

  //! This as a gp_Trsf2d (parts copied as they are); throws Standard_ConstructionError for the form gp_Other
  //! and when the columns of M are not orthonormal within 2e-12 (1e-12 for their dot product).
  Standard_EXPORT gp_Trsf2d Trsf2d() const;

private:
  gp_Mat2d myMatrix;
  gp_XY myLoc;
  gp_TrsfForm myForm;
  Standard_Real myScale;
};

TKMATHLITE_NS_END

#include "gp_Trsf2d.hxx"

TKMATHLITE_NS_BEGIN

inline void gp_GTrsf2d::SetTrsf2d(const gp_Trsf2d& theT)
{
  myForm = theT.myForm;
  myMatrix = theT.myMatrix;
  myLoc = theT.myLoc;
  myScale = theT.myScale;
}

inline gp_GTrsf2d::gp_GTrsf2d(const gp_Trsf2d& theT)
{
  myForm = theT.myForm;
  myMatrix = theT.myMatrix;
  myLoc = theT.myLoc;
  myScale = theT.myScale;
}

TKMATHLITE_CHECKED_INLINE void gp_GTrsf2d::SetValue(const Standard_Integer theRow, const Standard_Integer theCol,
                                                    const Standard_Real theValue)
{
  Standard_OutOfRange_Raise_if(theRow < 1 || theRow > 2 || theCol < 1 || theCol > 3,
                               "gp_GTrsf2d::SetValue: index outside rows 1..2, columns 1..3");
  if (theCol == 3)
  {
    myLoc.SetCoord(theRow, theValue);
  }
  else
  {
    myMatrix.SetValue(theRow, theCol, theValue);
  }
  myForm = gp_Other;
}

TKMATHLITE_CHECKED_INLINE Standard_Real gp_GTrsf2d::Value(const Standard_Integer theRow,
                                                          const Standard_Integer theCol) const
{
  Standard_OutOfRange_Raise_if(theRow < 1 || theRow > 2 || theCol < 1 || theCol > 3,
                               "gp_GTrsf2d::Value: index outside rows 1..2, columns 1..3");
  if (theCol == 3)
  {
    return myLoc.Coord(theRow);
  }
  if (myForm == gp_Other)
  {
    return myMatrix.Value(theRow, theCol);
  }
  return myScale * myMatrix.Value(theRow, theCol);
}

inline void gp_GTrsf2d::Transforms(gp_XY& theCoord) const
{
  theCoord.Multiply(myMatrix);
  if (!(myForm == gp_Other) && !(myScale == 1.0))
  {
    theCoord.Multiply(myScale);
  }
  theCoord.Add(myLoc);
}

inline void gp_GTrsf2d::Transforms(Standard_Real& theX, Standard_Real& theY) const
{
  gp_XY aPoint(theX, theY);
  aPoint.Multiply(myMatrix);
  if (!(myForm == gp_Other) && !(myScale == 1.0))
  {
    aPoint.Multiply(myScale);
  }
  aPoint.Add(myLoc);
  aPoint.Coord(theX, theY);
}

TKMATHLITE_NS_END

#endif
