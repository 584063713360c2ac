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

//! Nothing to declare: handles are not part of this library.
#define DEFINE_STANDARD_HANDLE(theClass, theBase)

#endif
