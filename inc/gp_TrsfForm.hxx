// TKMath-lite: gp_TrsfForm, the kind of geometric transformation a gp_Trsf holds.
#ifndef TKMathLite_gp_TrsfForm_hxx
#define TKMathLite_gp_TrsfForm_hxx

#include "Standard_Macro.hxx"

TKMATHLITE_NS_BEGIN

//! Kind of a transformation; gp_Trsf uses it to pick cheaper code paths. Values 0..8, in this order.
enum gp_TrsfForm
{
  gp_Identity,     //!< leaves every point where it is
  gp_Rotation,     //!< rotation about an axis (possibly not through the origin)
  gp_Translation,  //!< pure translation
  gp_PntMirror,    //!< symmetry through a point (scale -1)
  gp_Ax1Mirror,    //!< half-turn about an axis
  gp_Ax2Mirror,    //!< reflection in a plane (scale -1)
  gp_Scale,        //!< uniform scaling about a point
  gp_CompoundTrsf, //!< any composition of the kinds above
  gp_Other         //!< the linear part is not a similarity
};

TKMATHLITE_NS_END

#endif
