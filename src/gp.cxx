// TKMath-lite: the package statics of gp (standard points, directions, axes and frames of space and plane).
#include "gp.hxx"

#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Ax2d.hxx"
#include "gp_Dir.hxx"
#include "gp_Dir2d.hxx"
#include "gp_Pnt.hxx"
#include "gp_Pnt2d.hxx"

TKMATHLITE_NS_BEGIN

// Each object is built on the first call and lives until the end of the program, so the
// returned reference is the same on every call.

const gp_Pnt& gp::Origin()
{
  static const gp_Pnt aOrigin(0., 0., 0.);
  return aOrigin;
}

const gp_Dir& gp::DX()
{
  static const gp_Dir aDX(1., 0., 0.);
  return aDX;
}

const gp_Dir& gp::DY()
{
  static const gp_Dir aDY(0., 1., 0.);
  return aDY;
}

const gp_Dir& gp::DZ()
{
  static const gp_Dir aDZ(0., 0., 1.);
  return aDZ;
}

const gp_Ax1& gp::OX()
{
  static const gp_Ax1 aOX(gp_Pnt(0., 0., 0.), gp_Dir(1., 0., 0.));
  return aOX;
}

const gp_Ax1& gp::OY()
{
  static const gp_Ax1 aOY(gp_Pnt(0., 0., 0.), gp_Dir(0., 1., 0.));
  return aOY;
}

const gp_Ax1& gp::OZ()
{
  static const gp_Ax1 aOZ(gp_Pnt(0., 0., 0.), gp_Dir(0., 0., 1.));
  return aOZ;
}

const gp_Ax2& gp::XOY()
{
  static const gp_Ax2 aXOY(gp_Pnt(0., 0., 0.), gp_Dir(0., 0., 1.), gp_Dir(1., 0., 0.));
  return aXOY;
}

const gp_Ax2& gp::ZOX()
{
  static const gp_Ax2 aZOX(gp_Pnt(0., 0., 0.), gp_Dir(0., 1., 0.), gp_Dir(0., 0., 1.));
  return aZOX;
}

const gp_Ax2& gp::YOZ()
{
  static const gp_Ax2 aYOZ(gp_Pnt(0., 0., 0.), gp_Dir(1., 0., 0.), gp_Dir(0., 1., 0.));
  return aYOZ;
}

const gp_Pnt2d& gp::Origin2d()
{
  static const gp_Pnt2d aOrigin2d(0., 0.);
  return aOrigin2d;
}

const gp_Dir2d& gp::DX2d()
{
  static const gp_Dir2d aDX2d(1., 0.);
  return aDX2d;
}

const gp_Dir2d& gp::DY2d()
{
  static const gp_Dir2d aDY2d(0., 1.);
  return aDY2d;
}

const gp_Ax2d& gp::OX2d()
{
  static const gp_Ax2d aOX2d(gp_Pnt2d(0., 0.), gp_Dir2d(1., 0.));
  return aOX2d;
}

const gp_Ax2d& gp::OY2d()
{
  static const gp_Ax2d aOY2d(gp_Pnt2d(0., 0.), gp_Dir2d(0., 1.));
  return aOY2d;
}

TKMATHLITE_NS_END
