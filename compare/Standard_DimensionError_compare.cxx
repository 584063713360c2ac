// TKMath-lite comparison cases: Standard_DimensionError and Standard_DimensionMismatch against OCCT 7.6.3 (they
// declare no member of their own; these are families of the Standard_Failure members): construction, message,
// Raise and Reraise (the class that escapes), the base classes that catch them, and the _Raise_if macros.
#include "harness/Compare_Build.hxx"

#include <sstream>
#include <string>

#include <Standard_DimensionError.hxx>
#include <Standard_DimensionMismatch.hxx>
#include <Standard_DomainError.hxx>
#include <Standard_Failure.hxx>
#include <Standard_SStream.hxx>

CMP_SIDE_BEGIN

CMP_BUILDER static const char* dimensionMessage(cmp::In& in)
{
  static const char* const kMessages[] = {nullptr, "", "gp_Torus::theCoefficients(): Dimension mismatch", "a\nb"};
  return kMessages[in.pick(4)];
}

//! The class, the message, and which of the base classes it is a kind of.
static void emitDimensionFailure(cmp::Out& out, const Standard_Failure& theFailure)
{
  out.text(exceptionName(typeid(theFailure)));
  out.text(theFailure.GetMessageString());
  out.put(dynamic_cast<const Standard_DomainError*>(&theFailure) != nullptr);
  out.put(dynamic_cast<const Standard_DimensionError*>(&theFailure) != nullptr);
  out.put(dynamic_cast<const Standard_DimensionMismatch*>(&theFailure) != nullptr);
}

CMP_CASE_N(Standard_Failure, "Standard_Failure(Standard_CString)", dimension_errors, 100)
{
  const char* aMessage = dimensionMessage(in);
  if (in.flag())
  {
    const Standard_DimensionError anError(aMessage);
    emitDimensionFailure(out, anError);
  }
  else
  {
    const Standard_DimensionMismatch anError(aMessage);
    emitDimensionFailure(out, anError);
  }
}

CMP_CASE_N(Standard_Failure, "Standard_Failure()", dimension_errors, 20)
{
  if (in.flag())
  {
    const Standard_DimensionError anError;
    emitDimensionFailure(out, anError);
  }
  else
  {
    const Standard_DimensionMismatch anError;
    emitDimensionFailure(out, anError);
  }
}

// Raise throws the class itself; the handlers tried from the most derived down say which catches it.
CMP_CASE_N(Standard_Failure, "Raise(Standard_CString)", dimension_errors, 100)
{
  const char* aMessage = dimensionMessage(in);
  const bool isMismatch = in.flag();
  try
  {
    if (isMismatch)
    {
      Standard_DimensionMismatch::Raise(aMessage != nullptr ? aMessage : "");
    }
    else
    {
      Standard_DimensionError::Raise(aMessage != nullptr ? aMessage : "");
    }
  }
  catch (const Standard_DimensionMismatch& theError)
  {
    out.put(2);
    emitDimensionFailure(out, theError);
  }
  catch (const Standard_DimensionError& theError)
  {
    out.put(1);
    emitDimensionFailure(out, theError);
  }
}

CMP_CASE_N(Standard_Failure, "Raise(Standard_SStream)", dimension_errors, 100)
{
  Standard_SStream aStream;
  aStream << "length " << in.pick(40);
  out.text(aStream.str());
  if (in.flag())
  {
    Standard_DimensionMismatch::Raise(aStream);
  }
  else
  {
    Standard_DimensionError::Raise(aStream);
  }
}

CMP_CASE_N(Standard_Failure, "Reraise()", dimension_errors, 100)
{
  try
  {
    if (in.flag())
    {
      Standard_DimensionMismatch anError(dimensionMessage(in));
      Standard_Failure& aBase = anError;
      aBase.Reraise();
    }
    else
    {
      Standard_DimensionError anError(dimensionMessage(in));
      Standard_Failure& aBase = anError;
      aBase.Reraise();
    }
  }
  catch (const Standard_DomainError& theError)
  {
    emitDimensionFailure(out, theError);
  }
}

// The header-inline checks: thrown when the condition holds, unless the user side defines No_Exception or
// No_<Class> (then both sides skip them alike).
CMP_CASE_N(Standard_Failure, "Raise(Standard_CString)", dimension_raise_if, 100)
{
  const bool isFailing = in.flag();
  if (in.flag())
  {
    Standard_DimensionError_Raise_if(isFailing, "Standard_DimensionError_Raise_if");
  }
  else
  {
    Standard_DimensionMismatch_Raise_if(isFailing, "Standard_DimensionMismatch_Raise_if");
  }
  out.put(isFailing);
}

CMP_SIDE_END
