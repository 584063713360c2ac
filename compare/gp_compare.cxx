// TKMath-lite comparison cases: the package statics of gp against OCCT 7.6.3.
#include "harness/Compare_Build2d.hxx"

#include <gp.hxx>
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax2d.hxx>
#include <gp_Dir.hxx>
#include <gp_Dir2d.hxx>
#include <gp_Pnt.hxx>
#include <gp_Pnt2d.hxx>

CMP_SIDE_BEGIN

// Each case emits the object twice, through two calls, and whether both calls gave the same object.

CMP_CASE_N(gp, "Resolution()", random, 10)
{
  (void)in;
  out.put(gp::Resolution());
}

CMP_CASE_N(gp, "Origin()", random, 10)
{
  (void)in;
  emit(out, gp::Origin());
  out.put(&gp::Origin() == &gp::Origin());
}

CMP_CASE_N(gp, "DX()", random, 10)
{
  (void)in;
  emit(out, gp::DX());
  out.put(&gp::DX() == &gp::DX());
}

CMP_CASE_N(gp, "DY()", random, 10)
{
  (void)in;
  emit(out, gp::DY());
  out.put(&gp::DY() == &gp::DY());
}

CMP_CASE_N(gp, "DZ()", random, 10)
{
  (void)in;
  emit(out, gp::DZ());
  out.put(&gp::DZ() == &gp::DZ());
}

CMP_CASE_N(gp, "OX()", random, 10)
{
  (void)in;
  emit(out, gp::OX());
  out.put(&gp::OX() == &gp::OX());
}

CMP_CASE_N(gp, "OY()", random, 10)
{
  (void)in;
  emit(out, gp::OY());
  out.put(&gp::OY() == &gp::OY());
}

CMP_CASE_N(gp, "OZ()", random, 10)
{
  (void)in;
  emit(out, gp::OZ());
  out.put(&gp::OZ() == &gp::OZ());
}

CMP_CASE_N(gp, "XOY()", random, 10)
{
  (void)in;
  emit(out, gp::XOY());
  out.put(&gp::XOY() == &gp::XOY());
}

CMP_CASE_N(gp, "ZOX()", random, 10)
{
  (void)in;
  emit(out, gp::ZOX());
  out.put(&gp::ZOX() == &gp::ZOX());
}

CMP_CASE_N(gp, "YOZ()", random, 10)
{
  (void)in;
  emit(out, gp::YOZ());
  out.put(&gp::YOZ() == &gp::YOZ());
}

CMP_CASE_N(gp, "Origin2d()", random, 10)
{
  (void)in;
  emit(out, gp::Origin2d());
  out.put(&gp::Origin2d() == &gp::Origin2d());
}

CMP_CASE_N(gp, "DX2d()", random, 10)
{
  (void)in;
  emit(out, gp::DX2d());
  out.put(&gp::DX2d() == &gp::DX2d());
}

CMP_CASE_N(gp, "DY2d()", random, 10)
{
  (void)in;
  emit(out, gp::DY2d());
  out.put(&gp::DY2d() == &gp::DY2d());
}

CMP_CASE_N(gp, "OX2d()", random, 10)
{
  (void)in;
  emit(out, gp::OX2d());
  out.put(&gp::OX2d() == &gp::OX2d());
}

CMP_CASE_N(gp, "OY2d()", random, 10)
{
  (void)in;
  emit(out, gp::OY2d());
  out.put(&gp::OY2d() == &gp::OY2d());
}

CMP_SIDE_END
