// TKMath-lite example: a rotation turned from axis and angle into a matrix and into yaw, pitch and
// roll. The same text builds against OCCT's headers and against ours.

#include <gp_Quaternion.hxx>

#include <cstdio>

namespace
{

//! Rotates a quarter turn about X, then reads the rotation back as a matrix and as yaw-pitch-roll.
void runQuarterTurnAboutX()
{
  gp_Quaternion aRotation;
  aRotation.SetVectorAndAngle(gp_Vec(1.0, 0.0, 0.0), M_PI_2);

  const gp_Mat aMatrix = aRotation.GetMatrix();
  for (int aRow = 1; aRow <= 3; ++aRow)
  {
    std::printf("row %d: (%.17g, %.17g, %.17g)\n", aRow, aMatrix(aRow, 1), aMatrix(aRow, 2), aMatrix(aRow, 3));
  }

  Standard_Real aYaw = 0.0;
  Standard_Real aPitch = 0.0;
  Standard_Real aRoll = 0.0;
  aRotation.GetEulerAngles(gp_YawPitchRoll, aYaw, aPitch, aRoll);
  std::printf("yaw %.17g, pitch %.17g, roll %.17g\n", aYaw, aPitch, aRoll);
}

} // namespace

int main()
{
  runQuarterTurnAboutX();
  return 0;
}
