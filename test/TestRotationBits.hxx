// TKMath-lite unit tests: the exact bits of a rotation, worked out step by step as gp_Mat::SetRotation, gp_Trsf
// and gp_XYZ::Multiply compute them (every operation rounded on its own: the tests are built with
// -ffp-contract=off), so that a test of a rotated point, vector or direction can assert its bits.
#ifndef TKMathLite_TestRotationBits_hxx
#define TKMathLite_TestRotationBits_hxx

#include <cmath>

namespace tkml_test
{
//! Nine entries, row by row: m[i][j] is M(i + 1, j + 1).
struct Matrix3
{
  double m[3][3];
};

//! Three coordinates.
struct Triple
{
  double x, y, z;
};

//! gp_Mat::SetRotation(axis, theAngle): the unit axis n = axis / |axis| = (A, B, C); per entry
//! (K(i,j) sin + I(i,j)) + P(i,j) (1 - cos), with K the cross-product matrix of n and P the rows
//! (-C C - B B, A B, A C), (A B, -A A - C C, B C), (A C, B C, -A A - B B).
inline Matrix3 rotationMatrix(const double theAxisX, const double theAxisY, const double theAxisZ,
                              const double theAngle)
{
  const double aLength = std::sqrt(theAxisX * theAxisX + theAxisY * theAxisY + theAxisZ * theAxisZ);
  const double anA = theAxisX / aLength, aB = theAxisY / aLength, aC = theAxisZ / aLength;
  const double aSin = std::sin(theAngle);
  const double aCosComplement = 1.0 - std::cos(theAngle);
  const double aCross[3][3] = {{0.0, -aC, aB}, {aC, 0.0, -anA}, {-aB, anA, 0.0}};
  const double aSquares[3][3] = {{-aC * aC - aB * aB, anA * aB, anA * aC},
                                 {anA * aB, -anA * anA - aC * aC, aB * aC},
                                 {anA * aC, aB * aC, -anA * anA - aB * aB}};
  Matrix3 aResult;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      const double anIdentity = i == j ? 1.0 : 0.0;
      aResult.m[i][j] = (aCross[i][j] * aSin + anIdentity) + aSquares[i][j] * aCosComplement;
    }
  }
  return aResult;
}

//! M v, each row summed left to right (gp_XYZ::Multiply(gp_Mat)).
inline Triple times(const Matrix3& theM, const Triple& theV)
{
  Triple aResult;
  aResult.x = theM.m[0][0] * theV.x + theM.m[0][1] * theV.y + theM.m[0][2] * theV.z;
  aResult.y = theM.m[1][0] * theV.x + theM.m[1][1] * theV.y + theM.m[1][2] * theV.z;
  aResult.z = theM.m[2][0] * theV.x + theM.m[2][1] * theV.y + theM.m[2][2] * theV.z;
  return aResult;
}

//! A rotation about the axis through theCentre (gp_Trsf::SetRotation(gp_Ax1, angle)): its matrix, and its
//! translation t = M (-p) + p.
struct Rotation
{
  Matrix3 matrix;
  Triple translation;
};

inline Rotation rotationAbout(const Triple& theCentre, const Triple& theAxis, const double theAngle)
{
  Rotation aResult;
  aResult.matrix = rotationMatrix(theAxis.x, theAxis.y, theAxis.z, theAngle);
  const Triple aMoved = times(aResult.matrix, Triple{-theCentre.x, -theCentre.y, -theCentre.z});
  aResult.translation = Triple{aMoved.x + theCentre.x, aMoved.y + theCentre.y, aMoved.z + theCentre.z};
  return aResult;
}

//! A point moved by the rotation (gp_Pnt::Transform, gp_Trsf::Transforms at scale 1): M p + t.
inline Triple rotatedPoint(const Rotation& theR, const Triple& theP)
{
  const Triple aTurned = times(theR.matrix, theP);
  return Triple{aTurned.x + theR.translation.x, aTurned.y + theR.translation.y, aTurned.z + theR.translation.z};
}

//! A vector turned by the rotation (gp_Vec::Transform): M v.
inline Triple rotatedVector(const Rotation& theR, const Triple& theV) { return times(theR.matrix, theV); }

//! A direction turned by the rotation (gp_Dir::Transform): M d, then divided by its length.
inline Triple rotatedDirection(const Rotation& theR, const Triple& theD)
{
  const Triple aTurned = times(theR.matrix, theD);
  const double aLength = std::sqrt(aTurned.x * aTurned.x + aTurned.y * aTurned.y + aTurned.z * aTurned.z);
  return Triple{aTurned.x / aLength, aTurned.y / aLength, aTurned.z / aLength};
}
} // namespace tkml_test

#endif
