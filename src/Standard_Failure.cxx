// TKMath-lite: Standard_Failure.

#include "Standard_Failure.hxx"

#include <cxxabi.h>
#include <execinfo.h>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ostream>
#include <sstream>
#include <string>
#include <typeinfo>
#include <vector>

TKMATHLITE_NS_BEGIN

namespace
{
//! The unqualified class name of a failure's dynamic type (no namespace, as OCCT prints it).
std::string className(const Standard_Failure& theFailure)
{
  const char* aMangled = typeid(theFailure).name();
  int aStatus = 0;
  char* aPlain = abi::__cxa_demangle(aMangled, nullptr, nullptr, &aStatus);
  std::string aName = (aStatus == 0 && aPlain != nullptr) ? aPlain : aMangled;
  std::free(aPlain);
  const std::string::size_type aColon = aName.rfind("::");
  return aColon == std::string::npos ? aName : aName.substr(aColon + 2);
}

//! An owned copy of theText (new[]), or null when theText is null or empty: null stands for "".
char* copyText(const char* theText)
{
  if (theText == nullptr || *theText == '\0')
  {
    return nullptr;
  }
  const size_t aSize = std::strlen(theText) + 1;
  char* aCopy = new char[aSize];
  std::memcpy(aCopy, theText, aSize);
  return aCopy;
}

//! Replaces the owned text theSlot by a copy of theText (theText may point into theSlot's own text).
void replaceText(char*& theSlot, const char* theText)
{
  char* aCopy = copyText(theText);
  delete[] theSlot;
  theSlot = aCopy;
}

const char* textOf(const char* theOwned) { return theOwned != nullptr ? theOwned : ""; }

//! Frames recorded into the stack text of each new failure; 0 (the default) records none.
std::atomic<int> THE_STACK_FRAMES(0);

//! Frames this file adds on top of the caller's when it records a backtrace.
const int THE_OWN_FRAMES = 2;

//! The caller's backtrace framed as OCCT frames it, or nothing when recording is off.
char* recordedStack()
{
  const int aWanted = THE_STACK_FRAMES.load();
  if (aWanted <= 0)
  {
    return nullptr;
  }
  std::vector<void*> aFrames(static_cast<size_t>(aWanted + THE_OWN_FRAMES));
  const int aCount = backtrace(aFrames.data(), static_cast<int>(aFrames.size()));
  char** aSymbols = backtrace_symbols(aFrames.data(), aCount);
  std::string aText = "\n==Backtrace==";
  for (int i = THE_OWN_FRAMES; i < aCount; ++i)
  {
    aText += "\n";
    aText += aSymbols != nullptr ? aSymbols[i] : "?";
  }
  std::free(aSymbols);
  aText += "\n=============";
  return copyText(aText.c_str());
}
} // namespace

Standard_Failure::Standard_Failure() : myMessage(nullptr), myStackTrace(recordedStack()) {}

Standard_Failure::Standard_Failure(const Standard_Failure& theOther)
    : Standard_Transient(theOther), myMessage(copyText(theOther.myMessage)),
      myStackTrace(copyText(theOther.myStackTrace))
{
}

Standard_Failure::Standard_Failure(const Standard_CString theDesc)
    : myMessage(copyText(theDesc)), myStackTrace(recordedStack())
{
}

Standard_Failure::Standard_Failure(const Standard_CString theDesc, const Standard_CString theStackTrace)
    : myMessage(copyText(theDesc)), myStackTrace(copyText(theStackTrace))
{
}

Standard_Failure& Standard_Failure::operator=(const Standard_Failure& theOther)
{
  if (this != &theOther)
  {
    replaceText(myMessage, theOther.myMessage);
    replaceText(myStackTrace, theOther.myStackTrace);
  }
  return *this;
}

Standard_Failure::~Standard_Failure()
{
  delete[] myMessage;
  delete[] myStackTrace;
}

void Standard_Failure::Print(Standard_OStream& theStream) const
{
  // OCCT prints the address of the class's type descriptor (the same for every object of a class); the address
  // of the class's type_info plays that part here. Whether a message follows is decided by the message this
  // class stores, and what follows is the virtual GetMessageString (they differ for Standard_OutOfMemory,
  // which keeps its message in a buffer of its own and so prints none, as OCCT's does).
  theStream << static_cast<const void*>(&typeid(*this)) << " : " << className(*this);
  if (myMessage != nullptr)
  {
    theStream << ": " << GetMessageString();
  }
  theStream << textOf(myStackTrace);
}

Standard_CString Standard_Failure::GetMessageString() const { return textOf(myMessage); }

void Standard_Failure::SetMessageString(const Standard_CString theMessage) { replaceText(myMessage, theMessage); }

Standard_CString Standard_Failure::GetStackString() const { return textOf(myStackTrace); }

void Standard_Failure::SetStackString(const Standard_CString theStack) { replaceText(myStackTrace, theStack); }

void Standard_Failure::Reraise() { Throw(); }

void Standard_Failure::Reraise(const Standard_CString theMessage)
{
  SetMessageString(theMessage);
  Reraise();
}

void Standard_Failure::Reraise(const Standard_SStream& theReason)
{
  SetMessageString(theReason.str().c_str());
  Reraise();
}

void Standard_Failure::Raise(const Standard_CString theMessage)
{
  Standard_Failure anError;
  anError.Reraise(theMessage);
}

void Standard_Failure::Raise(const Standard_SStream& theReason)
{
  Standard_Failure anError;
  anError.Reraise(theReason);
}

Standard_Integer Standard_Failure::DefaultStackTraceLength() { return THE_STACK_FRAMES.load(); }

void Standard_Failure::SetDefaultStackTraceLength(Standard_Integer theNbStackTraces)
{
  THE_STACK_FRAMES.store(theNbStackTraces);
}

void Standard_Failure::Jump()
{
  // No handler frame exists outside OCCT's signal-catching mode, so OCCT reports and ends the process.
  std::fflush(stdout);
  std::fprintf(stderr, "*** Abort *** an exception was raised, but no catch was found.\n\t... The exception is:%s\n",
               GetMessageString());
  std::fflush(stderr);
  std::exit(1);
}

void Standard_Failure::Throw() const { throw *this; }

TKMATHLITE_NS_END
