// TKMath-lite: Standard_OutOfMemory, raised when memory cannot be allocated.
#ifndef TKMathLite_Standard_OutOfMemory_hxx
#define TKMathLite_Standard_OutOfMemory_hxx

#include "Standard_DefineException.hxx"
#include "Standard_SStream.hxx"
#include "Standard_ProgramError.hxx"

//! Throws Standard_OutOfMemory when CONDITION holds, unless No_Exception or No_Standard_OutOfMemory is defined.
#if defined(No_Exception) || defined(No_Standard_OutOfMemory)
#define Standard_OutOfMemory_Raise_if(CONDITION, MESSAGE)
#else
#define Standard_OutOfMemory_Raise_if(CONDITION, MESSAGE)                                                              \
  if (CONDITION)                                                                                                       \
    throw Standard_OutOfMemory(MESSAGE);
#endif

TKMATHLITE_NS_BEGIN

//! The failure of an allocation. Its message lives in a fixed buffer inside the object, so that making,
//! copying and throwing one allocates nothing; a longer message keeps its first 1023 characters.
class Standard_OutOfMemory : public Standard_ProgramError
{
  //! Throws *this by value, as a Standard_OutOfMemory.
  Standard_EXPORT void Throw() const Standard_OVERRIDE;

public:
  //! A failure with the given message; a null pointer is an empty message.
  Standard_EXPORT Standard_OutOfMemory(const Standard_CString theMessage = 0);

  //! The message held in the object's buffer; never a null pointer.
  Standard_EXPORT Standard_CString GetMessageString() const Standard_OVERRIDE;

  //! Copies at most 1023 characters of theMessage into the buffer (null: empty); a message taken from the
  //! buffer's own text is moved intact (OCCT's result for that depends on its C library's strncpy).
  Standard_EXPORT void SetMessageString(const Standard_CString theMessage) Standard_OVERRIDE;

  //! Throws a Standard_OutOfMemory with the given message.
  Standard_EXPORT static void Raise(const Standard_CString theMessage = "");
  Standard_EXPORT static void Raise(Standard_SStream& theMessage);

protected:
  //! Room for the message and its terminating zero.
  char myBuffer[1024];
};

TKMATHLITE_NS_END

#endif
