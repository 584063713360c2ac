// TKMath-lite: out-of-line members of gp_Ax3 (construction from one direction, mirrors, JSON).
#include "gp_Ax3.hxx"

#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Dir.hxx"
#include "gp_Pnt.hxx"
#include "gp_XYZ.hxx"
#include "Precision.hxx"
#include "TKMathLite_Frames.hxx"

TKMATHLITE_NS_BEGIN

TKMATHLITE_FLATTEN gp_Ax3::gp_Ax3(const gp_Pnt& theP, const gp_Dir& theV) : axis(theP, theV)
{
  // Unlike gp_Ax2(P, V), X is kept as chosen, without a projection through theV. Computed on locals, written once.
  const gp_Dir aX = TKMathLite_Frames::NormalTo(theV);
  const gp_Dir aY = theV.Crossed(aX);
  vxdir = aX;
  vydir = aY;
}

// Kept out of line: inlined after a copy of the frame, it stalls on store forwarding (docs/performance.md).
Standard_NOINLINE void gp_Ax3::Mirror(const gp_Pnt& theP)
{
  axis.Mirror(theP);
  vxdir.Reverse();
  vydir.Reverse();
}

gp_Ax3 gp_Ax3::Mirrored(const gp_Pnt& theP) const
{
  gp_Ax3 aCopy = *this;
  aCopy.Mirror(theP);
  return aCopy;
}

void gp_Ax3::Mirror(const gp_Ax1& theA1)
{
  vydir.Mirror(theA1);
  vxdir.Mirror(theA1);
  axis.Mirror(theA1);
}

gp_Ax3 gp_Ax3::Mirrored(const gp_Ax1& theA1) const
{
  gp_Ax3 aCopy = *this;
  aCopy.Mirror(theA1);
  return aCopy;
}

void gp_Ax3::Mirror(const gp_Ax2& theA2)
{
  vydir.Mirror(theA2);
  vxdir.Mirror(theA2);
  axis.Mirror(theA2);
}

gp_Ax3 gp_Ax3::Mirrored(const gp_Ax2& theA2) const
{
  gp_Ax3 aCopy = *this;
  aCopy.Mirror(theA2);
  return aCopy;
}

void gp_Ax3::DumpJson(Standard_OStream& theOStream, Standard_Integer) const
{
  TKMathLite_Frames::DumpJson(theOStream, axis, vxdir, vydir);
}

Standard_Boolean gp_Ax3::InitFromJson(const Standard_SStream& theSStream, Standard_Integer& theStreamPos)
{
  return TKMathLite_Frames::InitFromJson(theSStream, theStreamPos, axis, vxdir, vydir, Precision::Angular());
}

TKMATHLITE_NS_END
