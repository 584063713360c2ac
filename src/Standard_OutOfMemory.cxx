// TKMath-lite: Standard_OutOfMemory.

#include "Standard_OutOfMemory.hxx"

#include <cstring>

TKMATHLITE_NS_BEGIN

Standard_OutOfMemory::Standard_OutOfMemory(const Standard_CString theMessage)
{
  myBuffer[0] = '\0';
  SetMessageString(theMessage);
}

Standard_CString Standard_OutOfMemory::GetMessageString() const { return myBuffer; }

void Standard_OutOfMemory::SetMessageString(const Standard_CString theMessage)
{
  if (theMessage == nullptr)
  {
    myBuffer[0] = '\0';
    return;
  }
  // memmove: a message taken from this buffer itself is moved intact (OCCT copies it with an overlapping
  // strncpy, whose result then depends on which strncpy the C library picked for the CPU).
  const size_t aLength = strnlen(theMessage, sizeof(myBuffer) - 1);
  std::memmove(myBuffer, theMessage, aLength);
  myBuffer[aLength] = '\0';
}

void Standard_OutOfMemory::Raise(const Standard_CString theMessage)
{
  Standard_OutOfMemory anError;
  anError.Reraise(theMessage);
}

void Standard_OutOfMemory::Raise(Standard_SStream& theMessage)
{
  Standard_OutOfMemory anError;
  anError.Reraise(theMessage);
}

void Standard_OutOfMemory::Throw() const { throw *this; }

TKMATHLITE_NS_END
