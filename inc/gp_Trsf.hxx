// TKMath-lite: gp_Trsf, a similarity of 3D space (rotation, translation, uniform scale, symmetries).
#ifndef TKMathLite_gp_Trsf_hxx
#define TKMathLite_gp_Trsf_hxx

#include "gp_TrsfForm.hxx"
#include "gp_Mat.hxx"
#include "gp_XYZ.hxx"
#if !defined(TKMATHLITE_LIGHT_HEADERS)
#include "NCollection_Mat4.hxx"
#endif
#include "Standard_ConstructionError.hxx"
#include "Standard_OStream.hxx"
#include "Standard_OutOfRange.hxx"
#include "Standard_ProgramError.hxx"
#include "Standard_SStream.hxx"

TKMATHLITE_NS_BEGIN

// In the light mode NCollection_Mat4.hxx is not included: GetMat4 needs it only where it is called.
template <typename Element_t> class NCollection_Mat4;
class gp_Ax1;
class gp_Ax2;
class gp_Ax3;
class gp_Pnt;
class gp_Quaternion;
class gp_Trsf2d;
class gp_Vec;

// Some platform headers (windows.h) provide a SetForm macro, which would rewrite the member name.
#if defined(SetForm)
#undef SetForm
#endif

//! The map x -> s * (M * x) + t of 3D space, with s the scale factor, M the homogeneous
//! (orthogonal, for every form except gp_Other) 3x3 matrix and t the translation; the form tags the kind.
class gp_Trsf
{
public:
  DEFINE_STANDARD_ALLOC

  //! The identity: form gp_Identity, scale 1, M the identity, t = (0, 0, 0).
  gp_Trsf();

  //! theT acting on the XY plane and leaving Z alone: its scale, form, 2x2 matrix (with 1 for Z) and
  //! translation (with Z 0). A line mirror becomes the half turn about that line: scale 1, matrix negated.
  Standard_EXPORT gp_Trsf(const gp_Trsf2d& theT);

  //! Point symmetry through theP: scale -1, M the identity, t = 2 * theP.
  void SetMirror(const gp_Pnt& theP);

  //! Half-turn about the axis theA1 (reflection in the line).
  Standard_EXPORT void SetMirror(const gp_Ax1& theA1);

  //! Reflection in the plane through theA2's origin spanned by its X and Y directions.
  Standard_EXPORT void SetMirror(const gp_Ax2& theA2);

  //! Rotation of theAng radians about the axis theA1 (right-hand rule about its direction).
  Standard_EXPORT void SetRotation(const gp_Ax1& theA1, const Standard_Real theAng);

  //! Rotation about the origin given by the quaternion theR (normalised by GetMatrix); no translation.
  Standard_EXPORT void SetRotation(const gp_Quaternion& theR);

  //! Replaces only the matrix by the rotation of theR and adjusts the form; scale and t are kept.
  Standard_EXPORT void SetRotationPart(const gp_Quaternion& theR);

  //! Uniform scale by theS about theP; throws Standard_ConstructionError when |theS| <= gp::Resolution()
  //! (form, scale and t are already assigned then, M is not).
  Standard_EXPORT void SetScale(const gp_Pnt& theP, const Standard_Real theS);

  //! The displacement that carries the frame theFromSystem1 onto theToSystem2 (origin onto origin,
  //! each direction onto the matching one).
  Standard_EXPORT void SetDisplacement(const gp_Ax3& theFromSystem1, const gp_Ax3& theToSystem2);

  //! The change of coordinates: a point's coordinates in theFromSystem1 become its coordinates in
  //! theToSystem2 (the inverse linear part of SetDisplacement).
  Standard_EXPORT void SetTransformation(const gp_Ax3& theFromSystem1, const gp_Ax3& theToSystem2);

  //! The change of coordinates from the absolute frame to the frame theToSystem.
  Standard_EXPORT void SetTransformation(const gp_Ax3& theToSystem);

  //! Rotation R followed by the translation theT; the form is gp_CompoundTrsf whatever the values.
  Standard_EXPORT void SetTransformation(const gp_Quaternion& R, const gp_Vec& theT);

  //! Translation by theV.
  void SetTranslation(const gp_Vec& theV);

  //! Translation carrying theP1 onto theP2.
  void SetTranslation(const gp_Pnt& theP1, const gp_Pnt& theP2);

  //! Replaces only t by theV and adjusts the form (a null t turns a translation into the identity).
  Standard_EXPORT void SetTranslationPart(const gp_Vec& theV);

  //! Replaces only the scale factor and adjusts the form; throws Standard_ConstructionError, changing
  //! nothing, when |theS| <= gp::Resolution().
  Standard_EXPORT void SetScaleFactor(const Standard_Real theS);

  //! Overrides the form tag; no check, any value is stored as given.
  void SetForm(const gp_TrsfForm theP) { myForm = theP; }

  //! Sets the 3x4 matrix row by row (aij, column 4 = translation). The 3x3 part is divided by the
  //! cube root of its determinant and orthogonalised; throws Standard_ConstructionError for a null determinant.
  Standard_EXPORT void SetValues(const Standard_Real a11, const Standard_Real a12, const Standard_Real a13,
                                 const Standard_Real a14, const Standard_Real a21, const Standard_Real a22,
                                 const Standard_Real a23, const Standard_Real a24, const Standard_Real a31,
                                 const Standard_Real a32, const Standard_Real a33, const Standard_Real a34);

  //! True when the scale factor is negative (the map reverses orientation); false for NaN.
  Standard_Boolean IsNegative() const { return (myScale < 0.0); }

  //! The form tag.
  gp_TrsfForm Form() const { return myForm; }

  //! s in x -> s * (M * x) + t; -1 for the point and plane mirrors.
  Standard_Real ScaleFactor() const { return myScale; }

  //! t in x -> s * (M * x) + t.
  const gp_XYZ& TranslationPart() const { return myLoc; }

  //! Axis and angle of the rotation carried by M (scale ignored); always returns true.
  Standard_EXPORT Standard_Boolean GetRotation(gp_XYZ& theAxis, Standard_Real& theAngle) const;

  //! The quaternion of the rotation carried by M (scale ignored).
  Standard_EXPORT gp_Quaternion GetRotation() const;

  //! The linear part s * M (for the scale and point-mirror forms only the diagonal is scaled).
  Standard_EXPORT gp_Mat VectorialPart() const;

  //! M itself, with s not applied.
  const gp_Mat& HVectorialPart() const { return myMatrix; }

  //! Entry (theRow, theCol) of the 3x4 matrix: s * Mij for theCol <= 3, t_i for theCol = 4;
  //! throws Standard_OutOfRange outside rows 1..3, columns 1..4. With No_Exception, a column above 4 reads
  //! t and one below 1 column 3, a row outside 1..3 row 3.
  Standard_Real Value(const Standard_Integer theRow, const Standard_Integer theCol) const;

  //! Replaces this by its inverse; throws Standard_ConstructionError when |s| <= gp::Resolution()
  //! (identity, translation and point mirror never throw).
  Standard_EXPORT void Invert();

  //! The inverse; throws as Invert.
  Standard_NODISCARD gp_Trsf Inverted() const
  {
    gp_Trsf aResult = *this;
    aResult.Invert();
    return aResult;
  }

  //! The composition this o theT (theT applied first).
  Standard_NODISCARD gp_Trsf Multiplied(const gp_Trsf& theT) const
  {
    gp_Trsf aResult(*this);
    aResult.Multiply(theT);
    return aResult;
  }

  Standard_NODISCARD gp_Trsf operator*(const gp_Trsf& theT) const { return Multiplied(theT); }

  //! Replaces this by this o theT; theT may be this object.
  Standard_EXPORT void Multiply(const gp_Trsf& theT);

  void operator*=(const gp_Trsf& theT) { Multiply(theT); }

  //! Replaces this by theT o this.
  Standard_EXPORT void PreMultiply(const gp_Trsf& theT);

  //! Replaces this by this composed theN times with itself: 0 gives the identity, a negative
  //! power inverts first (and then throws as Invert).
  Standard_EXPORT void Power(const Standard_Integer theN);

  //! The power theN of this, as Power computes it.
  Standard_NODISCARD gp_Trsf Powered(const Standard_Integer theN) const
  {
    gp_Trsf aResult = *this;
    aResult.Power(theN);
    return aResult;
  }

  //! Applies the map to the point (theX, theY, theZ) in place.
  void Transforms(Standard_Real& theX, Standard_Real& theY, Standard_Real& theZ) const;

  //! Applies the map to theCoord in place.
  void Transforms(gp_XYZ& theCoord) const;

  //! The 4x4 matrix of the map converted to T: rows 0..2 are Value(row, 1..4), the last row is 0 0 0 1; the
  //! identity form gives the identity matrix whatever M, t and s hold.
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

  //! Writes "Location", "Matrix" (M row by row), "shape" and "scale" as JSON fields with the stream's
  //! own number format; theDepth is ignored.
  Standard_EXPORT void DumpJson(Standard_OStream& theOStream, Standard_Integer theDepth = -1) const;

  //! Reads the fields DumpJson writes, starting at theStreamPos; on success advances theStreamPos and
  //! returns true, on failure returns false with theStreamPos unchanged (fields read so far are kept).
  Standard_EXPORT Standard_Boolean InitFromJson(const Standard_SStream& theSStream, Standard_Integer& theStreamPos);

  friend class gp_GTrsf;

protected:
  //! Makes M orthonormal by Gram-Schmidt on its columns and then on its rows; throws
  //! Standard_ConstructionError (M unchanged) when a vector collapses to null length.
  Standard_EXPORT void Orthogonalize();

private:
  Standard_Real myScale;
  gp_TrsfForm myForm;
  gp_Mat myMatrix;
  gp_XYZ myLoc;
};

TKMATHLITE_NS_END

#include "gp_Trsf2d.hxx"
#include "gp_Vec.hxx"
#include "gp_Pnt.hxx"

TKMATHLITE_NS_BEGIN

inline gp_Trsf::gp_Trsf() : myScale(1.0), myForm(gp_Identity), myMatrix(1, 0, 0, 0, 1, 0, 0, 0, 1), myLoc(0.0, 0.0, 0.0)
{
}

// The setters below assign the fields in the order of OCCT's inline bodies (form, scale, then matrix and
// translation), so that the user's compiler sees the same statements.
inline void gp_Trsf::SetMirror(const gp_Pnt& theP)
{
  // x -> -x + 2P: the identity matrix with scale -1, and twice the centre as translation.
  myForm = gp_PntMirror;
  myScale = -1.0;
  myLoc = theP.XYZ();
  myMatrix.SetIdentity();
  myLoc.Multiply(2.0);
}

inline void gp_Trsf::SetTranslation(const gp_Vec& theV)
{
  myForm = gp_Translation;
  myScale = 1.0;
  myMatrix.SetIdentity();
  myLoc = theV.XYZ();
}

inline void gp_Trsf::SetTranslation(const gp_Pnt& theP1, const gp_Pnt& theP2)
{
  myForm = gp_Translation;
  myScale = 1.0;
  myMatrix.SetIdentity();
  myLoc = theP2.XYZ().Subtracted(theP1.XYZ());
}

TKMATHLITE_CHECKED_INLINE Standard_Real gp_Trsf::Value(const Standard_Integer theRow,
                                                       const Standard_Integer theCol) const
{
  Standard_OutOfRange_Raise_if(theRow < 1 || theRow > 3 || theCol < 1 || theCol > 4,
                               "gp_Trsf::Value: index outside rows 1..3, columns 1..4");
  // Columns 1..3 are the scaled matrix, column 4 the translation.
  return theCol < 4 ? myScale * myMatrix.Value(theRow, theCol) : myLoc.Coord(theRow);
}

TKMATHLITE_CHECKED_INLINE void gp_Trsf::Transforms(Standard_Real& theX, Standard_Real& theY, Standard_Real& theZ) const
{
  gp_XYZ aPoint(theX, theY, theZ);
  Transforms(aPoint);
  aPoint.Coord(theX, theY, theZ);
}

TKMATHLITE_CHECKED_INLINE void gp_Trsf::Transforms(gp_XYZ& theCoord) const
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
