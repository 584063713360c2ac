// TKMath-lite: the macro that declares an exception class derived from another.
#ifndef TKMathLite_Standard_DefineException_hxx
#define TKMathLite_Standard_DefineException_hxx

#include "Standard_Failure.hxx"

//! Declares class theClass derived from theBase (Standard_Failure or a descendant), with its
//! constructors, a Raise that throws it, and a Throw override so that Reraise keeps the class.
#define DEFINE_STANDARD_EXCEPTION(theClass, theBase)                                                                   \
  class theClass : public theBase                                                                                      \
  {                                                                                                                    \
    void Throw() const Standard_OVERRIDE { throw *this; }                                                              \
                                                                                                                       \
  public:                                                                                                              \
    theClass() : theBase() {}                                                                                          \
    theClass(Standard_CString theMessage) : theBase(theMessage) {}                                                     \
    theClass(Standard_CString theMessage, Standard_CString theStackTrace) : theBase(theMessage, theStackTrace) {}      \
    static void Raise(const Standard_CString theMessage = "")                                                          \
    {                                                                                                                  \
      theClass anError;                                                                                                \
      anError.Reraise(theMessage);                                                                                     \
    }                                                                                                                  \
    static void Raise(Standard_SStream& theMessage)                                                                    \
    {                                                                                                                  \
      theClass anError;                                                                                                \
      anError.Reraise(theMessage);                                                                                     \
    }                                                                                                                  \
  };

#define IMPLEMENT_STANDARD_EXCEPTION(theClass)

#if defined(__GNUC__)
#define TKMATHLITE_COLD_NOINLINE __attribute__((noinline, cold))
#else
#define TKMATHLITE_COLD_NOINLINE
#endif

TKMATHLITE_NS_BEGIN
//! Throws a TheFailure with theMessage. The _Raise_if checks of the inline members call this instead of
//! building and throwing the exception in place: the check then costs a comparison and a call on a cold
//! path, and the member stays small enough for the compiler to inline it where it is used.
template <class TheFailure>
[[noreturn]] TKMATHLITE_COLD_NOINLINE void TKMathLite_ThrowFailure(const Standard_CString theMessage)
{
  throw TheFailure(theMessage);
}
TKMATHLITE_NS_END

//! Nothing to declare: handles are not part of this library.
#define DEFINE_STANDARD_HANDLE(theClass, theBase)

#endif
