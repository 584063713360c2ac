// TKMath-lite comparison cases: Standard_Transient, the base of the exception classes, against OCCT 7.6.3.
// It holds no state of its own here; the cases check that construction, copy and assignment exist and never
// throw on either side.
#include "harness/Compare_Build.hxx"

#include <Standard_Transient.hxx>

CMP_SIDE_BEGIN

CMP_CASE_N(Standard_Transient, "Standard_Transient()", constant, 4)
{
  const Standard_Transient anObject;
  out.put(static_cast<int>(sizeof(anObject) >= sizeof(void*)));
}

CMP_CASE_N(Standard_Transient, "Standard_Transient(Standard_Transient)", constant, 4)
{
  const Standard_Transient anObject;
  const Standard_Transient aCopy(anObject);
  out.put(static_cast<int>(&aCopy != &anObject));
}

CMP_CASE_N(Standard_Transient, "operator=(Standard_Transient)", constant, 4)
{
  const Standard_Transient anObject;
  Standard_Transient aTarget;
  Standard_Transient& aResult = (aTarget = anObject);
  out.put(static_cast<int>(&aResult == &aTarget));
}

CMP_SIDE_END
