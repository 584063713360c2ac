// A consumer of OCCT's gp package: plain OCCT user code, no TKMath-lite in it. It places a valve
// (a yaw-pitch-roll orientation and a position), moves points with the resulting gp_Trsf, and
// interpolates between two orientations. CMakeLists.txt builds it against OCCT or TKMath-lite;
// the output is the same, bit for bit.
#include <gp_Pnt.hxx>
#include <gp_Quaternion.hxx>
#include <gp_QuaternionSLerp.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>

#include <cstdio>

namespace
{

void printPoint(const char* theName, const gp_Pnt& thePoint)
{
  std::printf("%-22s (%.17g, %.17g, %.17g)\n", theName, thePoint.X(), thePoint.Y(), thePoint.Z());
}

void printQuaternion(const char* theName, const gp_Quaternion& theQ)
{
  std::printf("%-22s (%.17g, %.17g, %.17g, %.17g)\n", theName, theQ.X(), theQ.Y(), theQ.Z(), theQ.W());
}

} // namespace

int main()
{
  // The valve's orientation: yaw 30 degrees, pitch 10, roll -5.
  gp_Quaternion anOrientation;
  anOrientation.SetEulerAngles(gp_YawPitchRoll, 30.0 * M_PI / 180.0, 10.0 * M_PI / 180.0, -5.0 * M_PI / 180.0);
  printQuaternion("orientation", anOrientation);

  // Its placement: the rotation, then a move to (1200, 350, 80).
  gp_Trsf aPlacement;
  aPlacement.SetRotation(anOrientation);
  aPlacement.SetTranslationPart(gp_Vec(1200.0, 350.0, 80.0));
  printPoint("flange centre", gp_Pnt(0.0, 0.0, 150.0).Transformed(aPlacement));
  printPoint("handle tip", gp_Pnt(45.0, -20.0, 210.0).Transformed(aPlacement));

  // Back again: the inverse placement gives the local coordinates.
  printPoint("handle tip, local",
             gp_Pnt(45.0, -20.0, 210.0).Transformed(aPlacement).Transformed(aPlacement.Inverted()));

  // The rotation part read back as yaw, pitch, roll and as axis and angle.
  const gp_Quaternion aBack = aPlacement.GetRotation();
  Standard_Real aYaw = 0.0, aPitch = 0.0, aRoll = 0.0;
  aBack.GetEulerAngles(gp_YawPitchRoll, aYaw, aPitch, aRoll);
  std::printf("%-22s (%.17g, %.17g, %.17g)\n", "yaw pitch roll", aYaw, aPitch, aRoll);
  gp_Vec anAxis;
  Standard_Real anAngle = 0.0;
  aBack.GetVectorAndAngle(anAxis, anAngle);
  std::printf("%-22s (%.17g, %.17g, %.17g) %.17g\n", "axis, angle", anAxis.X(), anAxis.Y(), anAxis.Z(), anAngle);

  // Halfway between the identity and the valve's orientation.
  gp_QuaternionSLerp aSlerp(gp_Quaternion(), anOrientation);
  gp_Quaternion aHalfway;
  aSlerp.Interpolate(0.5, aHalfway);
  printQuaternion("halfway", aHalfway);
  return 0;
}
