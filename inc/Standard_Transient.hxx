// TKMath-lite: Standard_Transient, the base class Standard_Failure derives from.
#ifndef TKMathLite_Standard_Transient_hxx
#define TKMathLite_Standard_Transient_hxx
#include "Standard.hxx"
#include "Standard_DefineAlloc.hxx"
#include "Standard_PrimitiveTypes.hxx"
TKMATHLITE_NS_BEGIN
//! Base class of Standard_Failure. OCCT manages these objects by reference-counted handles; the
//! handle machinery is outside this library, so only the class and its virtual destructor remain.
class Standard_Transient
{
public:
  Standard_Transient() {}
  Standard_Transient(const Standard_Transient&) {}
  Standard_Transient& operator=(const Standard_Transient&) { return *this; }
  virtual ~Standard_Transient() {}
};
TKMATHLITE_NS_END
#endif
