// TKMath-lite: Standard_Failure, the base of every exception the library throws.
#ifndef TKMathLite_Standard_Failure_hxx
#define TKMathLite_Standard_Failure_hxx

// What OCCT's run-time type header (not part of this library) brings along.
#include "Standard.hxx"
#include "Standard_Address.hxx"
#include "Standard_Stream.hxx"
#include "Standard_Transient.hxx"
#include "Standard_OStream.hxx"
#if !defined(TKMATHLITE_LIGHT_HEADERS)
#include <type_traits>
#include <typeinfo>
#if defined(__GNUC__) && ((__GNUC__ == 4 && __GNUC_MINOR__ >= 7) || (__GNUC__ > 4))
#include <tr2/type_traits>
#include <tuple>
#endif
#endif

#include "Standard_CString.hxx"
#include "Standard_SStream.hxx"

TKMATHLITE_NS_BEGIN

//! An error with a message and a stack text. It is thrown by value and caught by reference, as in OCCT.
class Standard_Failure : public Standard_Transient
{
public:
  //! A failure with an empty message.
  Standard_EXPORT Standard_Failure();
  Standard_EXPORT Standard_Failure(const Standard_Failure& theOther);
  //! A failure with the given message; a null pointer is an empty message.
  Standard_EXPORT Standard_Failure(const Standard_CString theDesc);
  Standard_EXPORT Standard_Failure(const Standard_CString theDesc, const Standard_CString theStackTrace);
  Standard_EXPORT Standard_Failure& operator=(const Standard_Failure& theOther);
  Standard_EXPORT ~Standard_Failure();

  //! Writes "address : ClassName", then ": message" when there is a message, then the stack text.
  Standard_EXPORT void Print(Standard_OStream& theStream) const;
  //! The message; never a null pointer.
  Standard_EXPORT virtual Standard_CString GetMessageString() const;
  Standard_EXPORT virtual void SetMessageString(const Standard_CString theMessage);
  //! The stack text: the one given, or a backtrace when SetDefaultStackTraceLength asked for one.
  Standard_EXPORT virtual Standard_CString GetStackString() const;
  Standard_EXPORT virtual void SetStackString(const Standard_CString theStack);

  //! Throws this object again, as its own most derived class.
  Standard_EXPORT void Reraise();
  //! Sets the message, then throws this object again.
  Standard_EXPORT void Reraise(const Standard_CString theMessage);
  Standard_EXPORT void Reraise(const Standard_SStream& theReason);

  //! Throws a Standard_Failure with the given message.
  Standard_EXPORT static void Raise(const Standard_CString theMessage = "");
  Standard_EXPORT static void Raise(const Standard_SStream& theReason);

  //! Frames of backtrace recorded in the stack text of each new failure (0, the default: none).
  Standard_EXPORT static Standard_Integer DefaultStackTraceLength();
  Standard_EXPORT static void SetDefaultStackTraceLength(Standard_Integer theNbStackTraces);

  //! Reports the failure on stderr and ends the process with status 1: with no OCCT handler frame
  //! to jump to, this is what OCCT does.
  Standard_EXPORT void Jump();

protected:
  //! Throws *this by value; each derived class throws itself.
  Standard_EXPORT virtual void Throw() const;

private:
  // Owned copies (new[]), or null for an empty text; kept as plain pointers so that this header needs
  // no <string>.
  char* myMessage;
  char* myStackTrace;
};

inline Standard_OStream& operator<<(Standard_OStream& theStream, const Standard_Failure& theFailure)
{
  theFailure.Print(theStream);
  return theStream;
}

TKMATHLITE_NS_END

#endif
