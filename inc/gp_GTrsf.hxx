// TKMath-lite: gp_GTrsf, an affine map of 3D space (any 3x3 matrix and a translation).
#ifndef TKMathLite_gp_GTrsf_hxx
#define TKMathLite_gp_GTrsf_hxx

#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Mat.hxx"
#include "gp_Trsf.hxx"
#include "gp_TrsfForm.hxx"
#include "gp_XYZ.hxx"
#include "Standard_ConstructionError.hxx"
#include "Standard_OutOfRange.hxx"

TKMATHLITE_NS_BEGIN

class gp_Trsf;
class gp_Mat;

// Some platform headers (windows.h) provide a SetForm macro, which would rewrite the member name.
#if defined(SetForm)
#undef SetForm
#endif

//! The map x -> M * x + t of 3D space for the form gp_Other (any matrix; the scale factor is then
//! meaningless, 0 as set here); for the other forms a gp_Trsf held as its parts, x -> s * (M * x) + t.
class gp_GTrsf
{
public:
  DEFINE_STANDARD_ALLOC

  //! The identity: form gp_Identity, M the identity, t = (0, 0, 0), scale 1.
  gp_GTrsf()
  {
    myForm = gp_Identity;
    myMatrix.SetScale(1.0);
    myLoc.SetCoord(0.0, 0.0, 0.0);
    myScale = 1.0;
  }

  //! The four parts of theT (form, M, t, scale), copied as they are.
  gp_GTrsf(const gp_Trsf& theT)
  {
    myForm = theT.Form();
    myMatrix = theT.myMatrix;
    myLoc = theT.TranslationPart();
    myScale = theT.ScaleFactor();
  }

  //! The map x -> theM * x + theV: form gp_Other, scale 0, whatever theM holds (singular, NaN).
  gp_GTrsf(const gp_Mat& theM, const gp_XYZ& theV) : myMatrix(theM), myLoc(theV)
  {
    myForm = gp_Other;
    myScale = 0.0;
  }

  //! The affinity that multiplies by theRatio the distance of each point to the line theA1 (the line stays
  //! fixed); form gp_Other. A ratio of 0 projects onto the line.
  void SetAffinity(const gp_Ax1& theA1, const Standard_Real theRatio);

  //! The affinity that multiplies by theRatio the distance of each point to the plane (origin, X and Y
  //! directions) of theA2; form gp_Other. A ratio of 0 projects onto the plane, -1 is the mirror.
  void SetAffinity(const gp_Ax2& theA2, const Standard_Real theRatio);

  //! Sets entry (theRow, theCol) of the 3x4 matrix (column 4 = t). Column 4 turns gp_Identity into
  //! gp_Translation; columns 1..3 first fold the scale into M and make the form gp_Other with scale 0.
  //! Throws Standard_OutOfRange outside rows 1..3, columns 1..4.
  void SetValue(const Standard_Integer theRow, const Standard_Integer theCol, const Standard_Real theValue);

  //! Replaces M by theMatrix; the form becomes gp_Other and the scale 0.
  void SetVectorialPart(const gp_Mat& theMatrix)
  {
    myMatrix = theMatrix;
    myForm = gp_Other;
    myScale = 0.0;
  }

  //! Replaces t by theCoord (no test for a null vector): gp_Identity becomes gp_Translation, gp_Translation,
  //! gp_CompoundTrsf and gp_Other stay, every other form becomes gp_CompoundTrsf.
  Standard_EXPORT void SetTranslationPart(const gp_XYZ& theCoord);

  //! Takes over the four parts of theT.
  void SetTrsf(const gp_Trsf& theT)
  {
    myForm = theT.myForm;
    myMatrix = theT.myMatrix;
    myLoc = theT.myLoc;
    myScale = theT.myScale;
  }

  //! True when det M < 0 (the scale is not looked at); false for NaN.
  Standard_Boolean IsNegative() const { return myMatrix.Determinant() < 0.0; }

  //! True when |det M| <= gp::Resolution(); false for NaN.
  Standard_Boolean IsSingular() const { return myMatrix.IsSingular(); }

  //! The form tag.
  gp_TrsfForm Form() const { return myForm; }

  //! Re-tags the form from M alone: gp_Other when M divided by the cube root of its determinant is not
  //! orthogonal within 1e-12, else gp_Other becomes gp_CompoundTrsf and other forms stay. M, t and the scale
  //! are kept. Throws Standard_ConstructionError, changing nothing, when |det M| < gp::Resolution().
  Standard_EXPORT void SetForm();

  //! t.
  const gp_XYZ& TranslationPart() const { return myLoc; }

  //! M itself (the scale of the forms other than gp_Other not applied).
  const gp_Mat& VectorialPart() const { return myMatrix; }

  //! Entry (theRow, theCol) of the 3x4 matrix: Mij (times the scale, but for gp_Other) for theCol <= 3, t_i
  //! for theCol = 4; throws Standard_OutOfRange outside rows 1..3, columns 1..4.
  Standard_Real Value(const Standard_Integer theRow, const Standard_Integer theCol) const;

  //! Same as Value.
  TKMATHLITE_CHECKED_INLINE Standard_Real operator()(const Standard_Integer theRow, const Standard_Integer theCol) const
  {
    return Value(theRow, theCol);
  }

  //! Replaces this by its inverse. gp_Other inverts M with no check (a singular M gives inf and NaN); the
  //! other forms go through gp_Trsf::Invert and throw as it does, changing nothing.
  Standard_EXPORT void Invert();

  //! The inverse; throws as Invert.
  Standard_NODISCARD gp_GTrsf Inverted() const
  {
    gp_GTrsf anInverse = *this;
    anInverse.Invert();
    return anInverse;
  }

  //! The composition this o theT (theT applied first).
  Standard_NODISCARD gp_GTrsf Multiplied(const gp_GTrsf& theT) const
  {
    gp_GTrsf aResult = *this;
    aResult.Multiply(theT);
    return aResult;
  }

  Standard_NODISCARD gp_GTrsf operator*(const gp_GTrsf& theT) const { return Multiplied(theT); }

  //! Replaces this by this o theT. With gp_Other on either side the parts are combined directly (the
  //! result is gp_Other and keeps this scale); otherwise through gp_Trsf::Multiply. theT may be this object.
  Standard_EXPORT void Multiply(const gp_GTrsf& theT);

  void operator*=(const gp_GTrsf& theT) { Multiply(theT); }

  //! Replaces this by theT o this, as Multiply does otherwise.
  Standard_EXPORT void PreMultiply(const gp_GTrsf& theT);

  //! Replaces this by this composed theN times with itself: 0 gives the identity, -1 the inverse. For
  //! gp_Other a power below -1 is NOT inverted (it is the power |theN|); other forms go through gp_Trsf::Power.
  Standard_EXPORT void Power(const Standard_Integer theN);

  //! The power theN of this, as Power computes it.
  Standard_NODISCARD gp_GTrsf Powered(const Standard_Integer theN) const
  {
    gp_GTrsf aResult = *this;
    aResult.Power(theN);
    return aResult;
  }

  //! Applies the map to theCoord in place.
  void Transforms(gp_XYZ& theCoord) const;

  //! Applies the map to the point (theX, theY, theZ) in place.
  void Transforms(Standard_Real& theX, Standard_Real& theY, Standard_Real& theZ) const;

  //! This as a gp_Trsf, the four parts copied as they are (no check that M is orthogonal); throws
  //! Standard_ConstructionError for the form gp_Other.
  gp_Trsf Trsf() const;

  //! The 4x4 matrix of the map converted to T: rows 0..2 are Value(row, 1..4), the last row is 0 0 0 1; the
  //! identity form gives the identity matrix whatever M, t and the scale hold.
  template <class T> TKMATHLITE_CHECKED_INLINE void GetMat4(NCollection_Mat4<T>& theMat) const
  {
    if (myForm == gp_Identity)
    {
      theMat.InitIdentity();
      return;
    }
    theMat.SetValue(0, 0, static_cast<T>(Value(1, 1)));
    theMat.SetValue(0, 1, static_cast<T>(Value(1, 2)));
    theMat.SetValue(0, 2, static_cast<T>(Value(1, 3)));
    theMat.SetValue(0, 3, static_cast<T>(Value(1, 4)));
    theMat.SetValue(1, 0, static_cast<T>(Value(2, 1)));
    theMat.SetValue(1, 1, static_cast<T>(Value(2, 2)));
    theMat.SetValue(1, 2, static_cast<T>(Value(2, 3)));
    theMat.SetValue(1, 3, static_cast<T>(Value(2, 4)));
    theMat.SetValue(2, 0, static_cast<T>(Value(3, 1)));
    theMat.SetValue(2, 1, static_cast<T>(Value(3, 2)));
    theMat.SetValue(2, 2, static_cast<T>(Value(3, 3)));
    theMat.SetValue(2, 3, static_cast<T>(Value(3, 4)));
    theMat.SetValue(3, 0, static_cast<T>(0));
    theMat.SetValue(3, 1, static_cast<T>(0));
    theMat.SetValue(3, 2, static_cast<T>(0));
    theMat.SetValue(3, 3, static_cast<T>(1));
  }

  //! Takes M from the upper-left 3x3 block of theMat and t from its last column (the last row is ignored);
  //! form gp_Other, scale 0.
  template <class T> TKMATHLITE_CHECKED_INLINE void SetMat4(const NCollection_Mat4<T>& theMat)
  {
    myForm = gp_Other;
    myScale = 0.0;
    myMatrix.SetValue(1, 1, theMat.GetValue(0, 0));
    myMatrix.SetValue(1, 2, theMat.GetValue(0, 1));
    myMatrix.SetValue(1, 3, theMat.GetValue(0, 2));
    myMatrix.SetValue(2, 1, theMat.GetValue(1, 0));
    myMatrix.SetValue(2, 2, theMat.GetValue(1, 1));
    myMatrix.SetValue(2, 3, theMat.GetValue(1, 2));
    myMatrix.SetValue(3, 1, theMat.GetValue(2, 0));
    myMatrix.SetValue(3, 2, theMat.GetValue(2, 1));
    myMatrix.SetValue(3, 3, theMat.GetValue(2, 2));
    myLoc.SetCoord(theMat.GetValue(0, 3), theMat.GetValue(1, 3), theMat.GetValue(2, 3));
  }

  //! Writes "className", then (for theDepth != 0) "matrix" and "loc" as nested records, then "shape" and
  //! "scale", as JSON fields; the nested records always use the default number format.
  Standard_EXPORT void DumpJson(Standard_OStream& theOStream, Standard_Integer theDepth = -1) const;

private:
  gp_Mat myMatrix;
  gp_XYZ myLoc;
  gp_TrsfForm myForm;
  Standard_Real myScale;
};

TKMATHLITE_CHECKED_INLINE void gp_GTrsf::SetAffinity(const gp_Ax1& theA1, const Standard_Real theRatio)
{
  // M = theRatio * I + (1 - theRatio) * D D^T keeps the axis direction D and scales what is normal to it;
  // t = P - M P keeps the axis point P fixed.
  myForm = gp_Other;
  myScale = 0.0;
  myMatrix.SetDot(theA1.Direction().XYZ());
  myMatrix.Multiply(1.0 - theRatio);
  myMatrix.SetDiagonal(myMatrix.Value(1, 1) + theRatio, myMatrix.Value(2, 2) + theRatio,
                       myMatrix.Value(3, 3) + theRatio);
  myLoc = theA1.Location().XYZ();
  myLoc.Reverse();
  myLoc.Multiply(myMatrix);
  myLoc.Add(theA1.Location().XYZ());
}

TKMATHLITE_CHECKED_INLINE void gp_GTrsf::SetAffinity(const gp_Ax2& theA2, const Standard_Real theRatio)
{
  // M = I + (theRatio - 1) * N N^T scales along the normal N only; t = -(M - I) P keeps the plane's point P.
  myForm = gp_Other;
  myScale = 0.0;
  myMatrix.SetDot(theA2.Direction().XYZ());
  myMatrix.Multiply(theRatio - 1.);
  myLoc = theA2.Location().XYZ();
  myLoc.Reverse();
  myLoc.Multiply(myMatrix);
  myMatrix.SetDiagonal(myMatrix.Value(1, 1) + 1., myMatrix.Value(2, 2) + 1., myMatrix.Value(3, 3) + 1.);
}

TKMATHLITE_CHECKED_INLINE void gp_GTrsf::SetValue(const Standard_Integer theRow, const Standard_Integer theCol,
                                                  const Standard_Real theValue)
{
  Standard_OutOfRange_Raise_if(theRow < 1 || theRow > 3 || theCol < 1 || theCol > 4,
                               "gp_GTrsf::SetValue: index outside rows 1..3, columns 1..4");
  if (theCol == 4)
  {
    myLoc.SetCoord(theRow, theValue);
    if (myForm == gp_Identity)
    {
      myForm = gp_Translation;
    }
    return;
  }
  // A similarity keeps its scale apart from M: fold it in before M becomes a general matrix.
  if (!(myForm == gp_Other) && !(myScale == 1.0))
  {
    myMatrix.Multiply(myScale);
  }
  myMatrix.SetValue(theRow, theCol, theValue);
  myForm = gp_Other;
  myScale = 0.0;
}

TKMATHLITE_CHECKED_INLINE Standard_Real gp_GTrsf::Value(const Standard_Integer theRow,
                                                        const Standard_Integer theCol) const
{
  Standard_OutOfRange_Raise_if(theRow < 1 || theRow > 3 || theCol < 1 || theCol > 4,
                               "gp_GTrsf::Value: index outside rows 1..3, columns 1..4");
  if (theCol == 4)
  {
    return myLoc.Coord(theRow);
  }
  if (myForm == gp_Other)
  {
    return myMatrix.Value(theRow, theCol);
  }
  return myScale * myMatrix.Value(theRow, theCol);
}

inline void gp_GTrsf::Transforms(gp_XYZ& theCoord) const
{
  theCoord.Multiply(myMatrix);
  if (!(myForm == gp_Other) && !(myScale == 1.0))
  {
    theCoord.Multiply(myScale);
  }
  theCoord.Add(myLoc);
}

inline void gp_GTrsf::Transforms(Standard_Real& theX, Standard_Real& theY, Standard_Real& theZ) const
{
  gp_XYZ aPoint(theX, theY, theZ);
  aPoint.Multiply(myMatrix);
  if (!(myForm == gp_Other) && !(myScale == 1.0))
  {
    aPoint.Multiply(myScale);
  }
  aPoint.Add(myLoc);
  aPoint.Coord(theX, theY, theZ);
}

TKMATHLITE_CHECKED_INLINE gp_Trsf gp_GTrsf::Trsf() const
{
  if (Form() == gp_Other)
  {
    throw Standard_ConstructionError("gp_GTrsf::Trsf() - the form gp_Other is not a similarity");
  }
  gp_Trsf aSimilarity;
  aSimilarity.myForm = myForm;
  aSimilarity.myScale = myScale;
  aSimilarity.myMatrix = myMatrix;
  aSimilarity.myLoc = myLoc;
  return aSimilarity;
}

TKMATHLITE_NS_END

#endif
