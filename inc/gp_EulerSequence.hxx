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
  //! Classic Euler angles: the same as gp_Intrinsic_ZXZ.
  gp_EulerAngles,

  //! Yaw, pitch and roll (nautical angles): the same as gp_Intrinsic_ZYX.
  gp_YawPitchRoll,

  //! Tait-Bryan orders: three distinct axes, fixed frame.
  gp_Extrinsic_XYZ,
  gp_Extrinsic_XZY,
  gp_Extrinsic_YZX,
  gp_Extrinsic_YXZ,
  gp_Extrinsic_ZXY,
  gp_Extrinsic_ZYX,

  //! Tait-Bryan orders: three distinct axes, moving frame.
  gp_Intrinsic_XYZ,
  gp_Intrinsic_XZY,
  gp_Intrinsic_YZX,
  gp_Intrinsic_YXZ,
  gp_Intrinsic_ZXY,
  gp_Intrinsic_ZYX,

  //! Proper Euler orders: the first and third axes are the same, fixed frame.
  gp_Extrinsic_XYX,
  gp_Extrinsic_XZX,
  gp_Extrinsic_YZY,
  gp_Extrinsic_YXY,
  gp_Extrinsic_ZYZ,
  gp_Extrinsic_ZXZ,

  //! Proper Euler orders: the first and third axes are the same, moving frame.
  gp_Intrinsic_XYX,
  gp_Intrinsic_XZX,
  gp_Intrinsic_YZY,
  gp_Intrinsic_YXY,
  gp_Intrinsic_ZXZ,
  gp_Intrinsic_ZYZ
};

TKMATHLITE_NS_END

#endif
