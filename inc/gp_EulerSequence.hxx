// TKMath-lite: gp_EulerSequence, the orders of three elementary rotations that make up a 3D rotation.
#ifndef TKMathLite_gp_EulerSequence_hxx
#define TKMathLite_gp_EulerSequence_hxx

#include "Standard_Macro.hxx"

TKMATHLITE_NS_BEGIN

//! Which three axes, in which order, describe a rotation as three angles. "Extrinsic" turns about the
//! fixed frame's axes, "Intrinsic" about the axes of the frame being turned. The numeric values are
//! OCCT's; a value outside them is read by gp_Quaternion as gp_EulerAngles.
enum gp_EulerSequence
{
  //! Z, then the new X, then the new Z: numerically handled exactly like gp_Intrinsic_ZXZ.
  gp_EulerAngles,

  //! Heading about Z, then elevation about the new Y, then bank about the new X (gp_Intrinsic_ZYX).
  gp_YawPitchRoll,

  //! Each of X, Y, Z used once (Cardan orders); every turn is about an axis of the fixed frame.
  gp_Extrinsic_XYZ,
  gp_Extrinsic_XZY,
  gp_Extrinsic_YZX,
  gp_Extrinsic_YXZ,
  gp_Extrinsic_ZXY,
  gp_Extrinsic_ZYX,

  //! Each of X, Y, Z used once; every turn is about an axis of the frame carried along.
  gp_Intrinsic_XYZ,
  gp_Intrinsic_XZY,
  gp_Intrinsic_YZX,
  gp_Intrinsic_YXZ,
  gp_Intrinsic_ZXY,
  gp_Intrinsic_ZYX,

  //! Axis repeated in first and last place; turns about the fixed frame.
  gp_Extrinsic_XYX,
  gp_Extrinsic_XZX,
  gp_Extrinsic_YZY,
  gp_Extrinsic_YXY,
  gp_Extrinsic_ZYZ,
  gp_Extrinsic_ZXZ,

  //! Axis repeated in first and last place; turns about the frame carried along.
  gp_Intrinsic_XYX,
  gp_Intrinsic_XZX,
  gp_Intrinsic_YZY,
  gp_Intrinsic_YXY,
  gp_Intrinsic_ZXZ,
  gp_Intrinsic_ZYZ
};

TKMATHLITE_NS_END

#endif
