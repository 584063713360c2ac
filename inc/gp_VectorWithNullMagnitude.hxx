// TKMath-lite: gp_VectorWithNullMagnitude, raised when a computation needs a vector of non-null magnitude.
#ifndef TKMathLite_gp_VectorWithNullMagnitude_hxx
#define TKMathLite_gp_VectorWithNullMagnitude_hxx

#include "Standard_DefineException.hxx"
#include "Standard_SStream.hxx"
#include "Standard_DomainError.hxx"

//! Throws gp_VectorWithNullMagnitude when CONDITION holds, unless No_Exception or No_gp_VectorWithNullMagnitude is
//! defined.
#if defined(No_Exception) || defined(No_gp_VectorWithNullMagnitude)
#define gp_VectorWithNullMagnitude_Raise_if(CONDITION, MESSAGE)
#else
#define gp_VectorWithNullMagnitude_Raise_if(CONDITION, MESSAGE)                                                        \
  if (CONDITION)                                                                                                       \
    throw gp_VectorWithNullMagnitude(MESSAGE);
#endif

TKMATHLITE_NS_BEGIN
DEFINE_STANDARD_EXCEPTION(gp_VectorWithNullMagnitude, Standard_DomainError)
TKMATHLITE_NS_END

#endif
