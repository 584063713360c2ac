// TKMath-lite: gp_Trsf2d, a similarity of the plane (rotation, translation, uniform scale, symmetries).
#ifndef TKMathLite_gp_Trsf2d_hxx
#define TKMathLite_gp_Trsf2d_hxx

#include "gp_TrsfForm.hxx"
#include "gp_Mat2d.hxx"
#include "gp_XY.hxx"
#include "Standard_ConstructionError.hxx"
#include "Standard_OutOfRange.hxx"

TKMATHLITE_NS_BEGIN

class gp_GTrsf2d;
class gp_Trsf;
class gp_Pnt2d;
class gp_Ax2d;
class gp_Vec2d;
class gp_XY;
class gp_Mat2d;

//! The map p -> s * (M * p) + t of the plane, with s the scale factor, M the (orthogonal, for the forms the
//! setters make) 2x2 matrix and t the translation; the form tags the kind.
class gp_Trsf2d
{
public:
  DEFINE_STANDARD_ALLOC

  //! The identity: form gp_Identity, scale 1, M the identity, t = (0, 0).
  gp_Trsf2d();

  //! The part of theT that acts on the XY plane: its scale, form, the upper-left 2x2 block of its matrix
  //! and the X and Y of its translation, copied as they are.
  gp_Trsf2d(const gp_Trsf& theT);

  //! Point symmetry through theP: scale -1, M the identity, t = 2 * theP.
  void SetMirror(const gp_Pnt2d& theP);

  //! Reflection in the line theA: scale -1, M = I - 2 d d^T for its direction d.
  Standard_EXPORT void SetMirror(const gp_Ax2d& theA);

  //! Rotation of theAng radians (counter-clockwise) about theP.
  void SetRotation(const gp_Pnt2d& theP, const Standard_Real theAng);

  //! Uniform scale by theS about theP; no check (0 is accepted).
  void SetScale(const gp_Pnt2d& theP, const Standard_Real theS);

  //! The change of coordinates from the frame theFromSystem1 to the frame theToSystem2 (each axis with its
  //! normal turned a quarter turn counter-clockwise).
  Standard_EXPORT void SetTransformation(const gp_Ax2d& theFromSystem1, const gp_Ax2d& theToSystem2);

  //! The change of coordinates from the absolute frame to the frame theToSystem.
  Standard_EXPORT void SetTransformation(const gp_Ax2d& theToSystem);

  //! Translation by theV.
  void SetTranslation(const gp_Vec2d& theV);

  //! Translation carrying theP1 onto theP2.
  void SetTranslation(const gp_Pnt2d& theP1, const gp_Pnt2d& theP2);

  //! Replaces only t by theV and adjusts the form (a t with both coordinates at most gp::Resolution() in
  //! magnitude turns a translation into the identity).
  Standard_EXPORT void SetTranslationPart(const gp_Vec2d& theV);

  //! Replaces only the scale factor and adjusts the form; no check (0 is accepted, Invert throws later).
  Standard_EXPORT void SetScaleFactor(const Standard_Real theS);

  //! True when the matrix M (not the scale factor) has a negative determinant; false for NaN.
  Standard_Boolean IsNegative() const { return (myMatrix.Determinant() < 0.0); }

  //! The form tag.
  gp_TrsfForm Form() const { return myForm; }

  //! s in p -> s * (M * p) + t; -1 for the point and line mirrors.
  Standard_Real ScaleFactor() const { return myScale; }

  //! t in p -> s * (M * p) + t.
  const gp_XY& TranslationPart() const { return myLoc; }

  //! The linear part s * M (for the scale and point-mirror forms only the diagonal is scaled).
  Standard_EXPORT gp_Mat2d VectorialPart() const;

  //! M itself, with s not applied.
  const gp_Mat2d& HVectorialPart() const { return myMatrix; }

  //! The rotation angle of M, atan2(M21, M11) in [-pi, pi]; throws Standard_NullValue when both are zero.
  Standard_EXPORT Standard_Real RotationPart() const;

  //! Entry (theRow, theCol) of the 2x3 matrix: s * Mij for theCol <= 2, t_i for theCol = 3; throws
  //! Standard_OutOfRange outside rows 1..2, columns 1..3. With No_Exception, a column above 3 reads t and
  //! one below 1 column 2, a row outside 1..2 row 2.
  Standard_Real Value(const Standard_Integer theRow, const Standard_Integer theCol) const;

  //! Replaces this by its inverse; throws Standard_ConstructionError, changing nothing, when |s| <=
  //! gp::Resolution() (identity, translation and point mirror never throw).
  Standard_EXPORT void Invert();

  //! The inverse; throws as Invert.
  Standard_NODISCARD gp_Trsf2d Inverted() const
  {
    gp_Trsf2d anInverse = *this;
    anInverse.Invert();
    return anInverse;
  }

  //! The composition this o theT (theT applied first).
  Standard_NODISCARD gp_Trsf2d Multiplied(const gp_Trsf2d& theT) const
  {
    gp_Trsf2d aResult(*this);
    aResult.Multiply(theT);
    return aResult;
  }

  Standard_NODISCARD gp_Trsf2d operator*(const gp_Trsf2d& theT) const { return Multiplied(theT); }

  //! Replaces this by this o theT; theT may be this object (its matrix products then are not squares).
  Standard_EXPORT void Multiply(const gp_Trsf2d& theT);

  void operator*=(const gp_Trsf2d& theT) { Multiply(theT); }

  //! Replaces this by theT o this.
  Standard_EXPORT void PreMultiply(const gp_Trsf2d& theT);

  //! Replaces this by this composed theN times with itself: 0 gives the identity, a negative power
  //! inverts first (and then throws as Invert); the identity stays as it is.
  Standard_EXPORT void Power(const Standard_Integer theN);

  //! The power theN of this, as Power computes it (a non-const member, as in the reference).
  gp_Trsf2d Powered(const Standard_Integer theN)
  {
    gp_Trsf2d aResult = *this;
    aResult.Power(theN);
    return aResult;
  }

  //! Applies the map to the point (theX, theY) in place.
  void Transforms(Standard_Real& theX, Standard_Real& theY) const;

  //! Applies the map to theCoord in place.
  void Transforms(gp_XY& theCoord) const;

  //! Sets the 2x3 matrix row by row (aij, column 3 = translation). The 2x2 part is divided by the square root
  //! of |det| and orthogonalised; throws Standard_ConstructionError for |det| < gp::Resolution(), or when
  //! orthogonalising meets a column or row of null length.
  Standard_EXPORT void SetValues(const Standard_Real a11, const Standard_Real a12, const Standard_Real a13,
                                 const Standard_Real a21, const Standard_Real a22, const Standard_Real a23);

  friend class gp_GTrsf2d;

protected:
  //! Makes M orthonormal by Gram-Schmidt on its columns and then on its rows; throws
  //! Standard_ConstructionError (M unchanged) when a vector collapses to null length.
  Standard_EXPORT void Orthogonalize();

private:
  Standard_Real myScale;
  gp_TrsfForm myForm;
  gp_Mat2d myMatrix;
  gp_XY myLoc;
};

TKMATHLITE_NS_END

#include "gp_Trsf.hxx"
#include "gp_Pnt2d.hxx"

TKMATHLITE_NS_BEGIN

inline gp_Trsf2d::gp_Trsf2d()
{
  myForm = gp_Identity;
  myScale = 1.0;
  myMatrix.SetIdentity();
  myLoc.SetCoord(0.0, 0.0);
}

TKMATHLITE_CHECKED_INLINE gp_Trsf2d::gp_Trsf2d(const gp_Trsf& theT)
    : myScale(theT.ScaleFactor()), myForm(theT.Form()), myLoc(theT.TranslationPart().X(), theT.TranslationPart().Y())
{
  const gp_Mat& aM = theT.HVectorialPart();
  myMatrix.myMat[0][0] = aM.Value(1, 1);
  myMatrix.myMat[0][1] = aM.Value(1, 2);
  myMatrix.myMat[1][0] = aM.Value(2, 1);
  myMatrix.myMat[1][1] = aM.Value(2, 2);
}

inline void gp_Trsf2d::SetRotation(const gp_Pnt2d& theP, const Standard_Real theAng)
{
  myForm = gp_Rotation;
  myScale = 1.0;
  myLoc = theP.XY();
  myLoc.Reverse();
  myMatrix.SetRotation(theAng);
  myLoc.Multiply(myMatrix);
  myLoc.Add(theP.XY());
}

inline void gp_Trsf2d::SetMirror(const gp_Pnt2d& theP)
{
  myForm = gp_PntMirror;
  myScale = -1.0;
  myMatrix.SetIdentity();
  myLoc = theP.XY();
  myLoc.Multiply(2.0);
}

inline void gp_Trsf2d::SetScale(const gp_Pnt2d& theP, const Standard_Real theS)
{
  myForm = gp_Scale;
  myScale = theS;
  myMatrix.SetIdentity();
  myLoc = theP.XY();
  myLoc.Multiply(1.0 - theS);
}

inline void gp_Trsf2d::SetTranslation(const gp_Vec2d& theV)
{
  myForm = gp_Translation;
  myScale = 1.0;
  myMatrix.SetIdentity();
  myLoc = theV.XY();
}

inline void gp_Trsf2d::SetTranslation(const gp_Pnt2d& theP1, const gp_Pnt2d& theP2)
{
  myForm = gp_Translation;
  myScale = 1.0;
  myMatrix.SetIdentity();
  myLoc = (theP2.XY()).Subtracted(theP1.XY());
}

TKMATHLITE_CHECKED_INLINE Standard_Real gp_Trsf2d::Value(const Standard_Integer theRow,
                                                         const Standard_Integer theCol) const
{
  Standard_OutOfRange_Raise_if(theRow < 1 || theRow > 2 || theCol < 1 || theCol > 3,
                               "gp_Trsf2d::Value: index outside rows 1..2, columns 1..3");
  // Columns 1 and 2 are the scaled matrix, column 3 the translation.
  if (theCol < 3)
  {
    return myScale * myMatrix.Value(theRow, theCol);
  }
  return myLoc.Coord(theRow);
}

inline void gp_Trsf2d::Transforms(Standard_Real& theX, Standard_Real& theY) const
{
  gp_XY aPoint(theX, theY);
  aPoint.Multiply(myMatrix);
  if (myScale != 1.0)
  {
    aPoint.Multiply(myScale);
  }
  aPoint.Add(myLoc);
  aPoint.Coord(theX, theY);
}

inline void gp_Trsf2d::Transforms(gp_XY& theCoord) const
{
  theCoord.Multiply(myMatrix);
  if (myScale != 1.0)
  {
    theCoord.Multiply(myScale);
  }
  theCoord.Add(myLoc);
}

TKMATHLITE_NS_END

#endif
