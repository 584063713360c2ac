// TKMath-lite: out-of-line members of gp_Ax2 (construction from one direction, mirrors, JSON).
#include "gp_Ax2.hxx"

#include "gp_Ax1.hxx"
#include "gp_Dir.hxx"
#include "gp_Pnt.hxx"
#include "gp_Vec.hxx"
#include "gp_XYZ.hxx"
#include "Precision.hxx"
#include "TKMathLite_Frames.hxx"

TKMATHLITE_NS_BEGIN

TKMATHLITE_FLATTEN gp_Ax2::gp_Ax2(const gp_Pnt& P, const gp_Dir& V) : axis(P, V)
{
  // SetXDirection(NormalTo(V)), step for step, on locals (V is N), the fields written once.
  const gp_Dir aX = V.CrossCrossed(TKMathLite_Frames::NormalTo(V), V);
  const gp_Dir aY = V.Crossed(aX);
  vxdir = aX;
  vydir = aY;
}

void gp_Ax2::Mirror(const gp_Pnt& P)
{
  gp_Pnt aOrigin = axis.Location();
  aOrigin.Mirror(P);
  axis.SetLocation(aOrigin);
  vxdir.Reverse();
  vydir.Reverse();
}

gp_Ax2 gp_Ax2::Mirrored(const gp_Pnt& P) const
{
  gp_Ax2 aCopy = *this;
  aCopy.Mirror(P);
  return aCopy;
}

void gp_Ax2::Mirror(const gp_Ax1& A1)
{
  vydir.Mirror(A1);
  vxdir.Mirror(A1);
  gp_Pnt aOrigin = axis.Location();
  aOrigin.Mirror(A1);
  axis.SetLocation(aOrigin);
  // The frame stays right-handed: the main direction is rebuilt from the mirrored X and Y.
  axis.SetDirection(vxdir.Crossed(vydir));
}

gp_Ax2 gp_Ax2::Mirrored(const gp_Ax1& A1) const
{
  gp_Ax2 aCopy = *this;
  aCopy.Mirror(A1);
  return aCopy;
}

void gp_Ax2::Mirror(const gp_Ax2& A2)
{
  vydir.Mirror(A2);
  vxdir.Mirror(A2);
  gp_Pnt aOrigin = axis.Location();
  aOrigin.Mirror(A2);
  axis.SetLocation(aOrigin);
  axis.SetDirection(vxdir.Crossed(vydir));
}

gp_Ax2 gp_Ax2::Mirrored(const gp_Ax2& A2) const
{
  gp_Ax2 aCopy = *this;
  aCopy.Mirror(A2);
  return aCopy;
}

void gp_Ax2::DumpJson(Standard_OStream& theOStream, Standard_Integer) const
{
  TKMathLite_Frames::DumpJson(theOStream, axis, vxdir, vydir);
}

Standard_Boolean gp_Ax2::InitFromJson(const Standard_SStream& theSStream, Standard_Integer& theStreamPos)
{
  return TKMathLite_Frames::InitFromJson(theSStream, theStreamPos, axis, vxdir, vydir, Precision::Confusion());
}

TKMATHLITE_NS_END
