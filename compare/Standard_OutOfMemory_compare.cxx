// TKMath-lite comparison cases: Standard_OutOfMemory (and its base Standard_ProgramError) against OCCT 7.6.3:
// the message in the object's own buffer (long ones cut, null ones empty, one taken from the buffer itself),
// Print, Raise and Reraise, and the handlers that catch it.
#include "harness/Compare_Build.hxx"

#include <sstream>
#include <string>

#include <Standard_OutOfMemory.hxx>
#include <Standard_ProgramError.hxx>
#include <Standard_SStream.hxx>

CMP_SIDE_BEGIN

//! Messages: none (a null pointer), empty, short, with line breaks, and around the 1023 characters kept.
CMP_BUILDER static std::string oomMessage(cmp::In& in, bool& isNull)
{
  static const size_t kLengths[] = {1022, 1023, 1024, 1025, 3000};
  isNull = false;
  switch (in.pick(6))
  {
  case 0:
    isNull = true;
    return std::string();
  case 1:
    return std::string();
  case 2:
    return "Standard_MMgr: out of memory";
  case 3:
    return "a: b\n\tc % d \"e\"";
  default:
  {
    std::string aText(kLengths[in.pick(5)], ' ');
    for (size_t i = 0; i < aText.size(); ++i)
    {
      aText[i] = static_cast<char>('a' + (i * 7) % 26);
    }
    return aText;
  }
  }
}

//! Print's text without the address it starts with.
static std::string printedWithoutAddress(const Standard_Failure& theFailure)
{
  std::stringstream aStream;
  theFailure.Print(aStream);
  const std::string aText = aStream.str();
  const std::string::size_type aSeparator = aText.find(" : ");
  return aSeparator == std::string::npos ? "(no address separator) " + aText : aText.substr(aSeparator + 3);
}

//! The dynamic class, the message, Print's text and the base classes it is a kind of.
static void emitOutOfMemory(cmp::Out& out, const Standard_Failure& theFailure)
{
  out.text(exceptionName(typeid(theFailure)));
  const char* aMessage = theFailure.GetMessageString();
  out.put(aMessage != nullptr);
  out.text(aMessage != nullptr ? aMessage : "(null)");
  out.text(printedWithoutAddress(theFailure));
  out.put(dynamic_cast<const Standard_ProgramError*>(&theFailure) != nullptr);
  out.put(dynamic_cast<const Standard_OutOfMemory*>(&theFailure) != nullptr);
}

CMP_CASE_N(Standard_OutOfMemory, "Standard_OutOfMemory(Standard_CString)", messages, 200)
{
  bool isNull = false;
  const std::string aMessage = oomMessage(in, isNull);
  if (in.pick(5) == 0)
  {
    const Standard_OutOfMemory anError; // the default argument
    emitOutOfMemory(out, anError);
    return;
  }
  const Standard_OutOfMemory anError(isNull ? nullptr : aMessage.c_str());
  emitOutOfMemory(out, anError);
  const Standard_OutOfMemory aCopy(anError);
  emitOutOfMemory(out, aCopy);
}

CMP_CASE_N(Standard_OutOfMemory, "GetMessageString() const", messages, 200)
{
  bool isNull = false;
  const std::string aMessage = oomMessage(in, isNull);
  const Standard_OutOfMemory anError(isNull ? nullptr : aMessage.c_str());
  const Standard_Failure& aBase = anError;
  out.text(aBase.GetMessageString()); // through the base: the override answers
  out.text(anError.GetMessageString());
}

CMP_CASE_N(Standard_OutOfMemory, "SetMessageString(Standard_CString)", messages, 300)
{
  bool isNull = false;
  const std::string aFirst = oomMessage(in, isNull);
  Standard_OutOfMemory anError(aFirst.c_str());
  const std::string aSecond = oomMessage(in, isNull);
  Standard_Failure& aBase = anError;
  aBase.SetMessageString(isNull ? nullptr : aSecond.c_str());
  emitOutOfMemory(out, anError);
}

CMP_CASE_N(Standard_OutOfMemory, "SetMessageString(Standard_CString)", own_buffer, 50)
{
  // The buffer's own text, from its start. From further in, OCCT copies overlapping bytes with strncpy: what comes
  // out depends on the strncpy glibc picks for the CPU (measured: neither a forward nor a backward copy), so
  // nothing to compare; the clone moves the text intact.
  bool isNull = false;
  const std::string aFirst = oomMessage(in, isNull);
  Standard_OutOfMemory anError(aFirst.c_str());
  anError.SetMessageString(anError.GetMessageString());
  out.text(anError.GetMessageString());
}

CMP_CASE_N(Standard_OutOfMemory, "Raise(Standard_CString)", messages, 200)
{
  bool isNull = false;
  const std::string aMessage = oomMessage(in, isNull);
  try
  {
    if (in.pick(4) == 0)
    {
      Standard_OutOfMemory::Raise(); // the default argument
    }
    Standard_OutOfMemory::Raise(isNull ? nullptr : aMessage.c_str());
  }
  catch (const Standard_ProgramError& theError)
  {
    emitOutOfMemory(out, theError);
    throw;
  }
}

CMP_CASE_N(Standard_OutOfMemory, "Raise(Standard_SStream)", messages, 200)
{
  bool isNull = false;
  const std::string aMessage = oomMessage(in, isNull);
  Standard_SStream aStream;
  aStream << aMessage << " #" << in.pick(100);
  try
  {
    Standard_OutOfMemory::Raise(aStream);
  }
  catch (const Standard_Failure& theError)
  {
    emitOutOfMemory(out, theError);
    throw;
  }
}

CMP_CASE_N(Standard_OutOfMemory, "Standard_OutOfMemory(Standard_CString)", reraise, 200)
{
  // Reraise through a Standard_Failure reference, with and without a new message, as its own class; the
  // message given to the base's own SetMessageString shows in Print, the override's does not
  bool isNull = false;
  const std::string aMessage = oomMessage(in, isNull);
  Standard_OutOfMemory anError("first");
  if (in.flag())
  {
    anError.Standard_Failure::SetMessageString("base's own");
  }
  Standard_Failure& aBase = anError;
  try
  {
    switch (in.pick(3))
    {
    case 0:
      aBase.Reraise();
      break;
    case 1:
      aBase.Reraise(isNull ? nullptr : aMessage.c_str());
      break;
    default:
    {
      Standard_SStream aReason;
      aReason << "reason: " << aMessage;
      aBase.Reraise(aReason);
      break;
    }
    }
  }
  catch (const Standard_OutOfMemory& theError)
  {
    out.put(1);
    emitOutOfMemory(out, theError);
    throw;
  }
  catch (const Standard_ProgramError& theError)
  {
    out.put(2);
    emitOutOfMemory(out, theError);
    throw;
  }
}

CMP_CASE_N(Standard_OutOfMemory, "Standard_OutOfMemory(Standard_CString)", program_error, 100)
{
  // Standard_ProgramError itself: built, printed, raised
  bool isNull = false;
  const std::string aMessage = oomMessage(in, isNull);
  const char* aText = isNull ? nullptr : aMessage.c_str();
  const Standard_ProgramError anError(aText);
  emitOutOfMemory(out, anError);
  if (in.flag())
  {
    Standard_ProgramError::Raise(aText);
  }
}

CMP_SIDE_END
