// TKMath-lite: gp, the package class: the resolution and the standard frames of reference of space and plane.
#ifndef TKMathLite_gp_hxx
#define TKMathLite_gp_hxx

#include "Standard.hxx"
#include "Standard_DefineAlloc.hxx"
// What OCCT's handle header (not part of this library) brings along.
#include "Standard_Address.hxx"
#include "Standard_Stream.hxx"
#include "Standard_Transient.hxx"
#include "Standard_Real.hxx"

TKMATHLITE_NS_BEGIN

class gp_Ax2;
class gp_Ax1;
class gp_Dir;
class gp_Pnt;
class gp_Pnt2d;
class gp_Dir2d;
class gp_Ax2d;

//! Package-level constants of gp. Each accessor returns a reference to one object made on first use.
class gp
{
public:
  DEFINE_STANDARD_ALLOC

  //! The smallest length gp treats as non-null: DBL_MIN, so "near zero" tests are nearly exact.
  static Standard_Real Resolution() { return RealSmall(); }

  //! The point (0, 0, 0).
  Standard_EXPORT static const gp_Pnt& Origin();
  //! The unit directions (1, 0, 0), (0, 1, 0) and (0, 0, 1).
  Standard_EXPORT static const gp_Dir& DX();
  Standard_EXPORT static const gp_Dir& DY();
  Standard_EXPORT static const gp_Dir& DZ();
  //! The axes through the origin along DX, DY and DZ.
  Standard_EXPORT static const gp_Ax1& OX();
  Standard_EXPORT static const gp_Ax1& OY();
  Standard_EXPORT static const gp_Ax1& OZ();
  //! The right-handed frames at the origin with main direction DZ, DY and DX respectively.
  Standard_EXPORT static const gp_Ax2& XOY();
  Standard_EXPORT static const gp_Ax2& ZOX();
  Standard_EXPORT static const gp_Ax2& YOZ();
  //! The plane point (0, 0).
  Standard_EXPORT static const gp_Pnt2d& Origin2d();
  //! The plane unit directions (1, 0) and (0, 1).
  Standard_EXPORT static const gp_Dir2d& DX2d();
  Standard_EXPORT static const gp_Dir2d& DY2d();
  //! The plane axes through the origin along DX2d and DY2d.
  Standard_EXPORT static const gp_Ax2d& OX2d();
  Standard_EXPORT static const gp_Ax2d& OY2d();
};

TKMATHLITE_NS_END

#endif
