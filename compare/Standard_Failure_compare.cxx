// TKMath-lite comparison cases: the exception classes against OCCT 7.6.3 — construction with and
// without a message, the message and stack texts, Print, Raise and Reraise (which class escapes),
// and which of OCCT's base classes catch each of them.
//
// Every case picks one of the eight classes with in.pick(8), so one member id covers them all; the
// class name is emitted as text, and a thrown exception's class is the harness's outcome.
#include "harness/Compare_Build.hxx"

#include <cstdio>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <Standard_ConstructionError.hxx>
#include <Standard_DomainError.hxx>
#include <Standard_Failure.hxx>
#include <Standard_NullValue.hxx>
#include <Standard_NumericError.hxx>
#include <Standard_OutOfRange.hxx>
#include <Standard_RangeError.hxx>
#include <Standard_SStream.hxx>
#include <gp_VectorWithNullMagnitude.hxx>

CMP_SIDE_BEGIN

//! Messages: none (a null pointer), empty, short, with punctuation and line breaks, long.
CMP_BUILDER static const char* failureMessage(cmp::In& in)
{
  static const char* const kMessages[] = {nullptr,
                                          "",
                                          "abc",
                                          "Illegal argument in Sqrt",
                                          "a: b\n\tc % d \"e\"",
                                          "a message long enough to leave any small-string buffer behind, "
                                          "and then some more words to be sure of it"};
  return kMessages[in.pick(6)];
}

//! Builds one of the eight classes (chosen by theKind) with no argument, a message, or a message
//! and a stack text (theArity 0, 1, 2), and hands it to theUse as a Standard_Failure.
template <typename TheUse>
static void withFailure(const int theKind, const int theArity, const char* theMessage, const char* theStack,
                        TheUse theUse)
{
#define CMP_FAILURE_KIND(theIndex, theClass)                                                                           \
  case theIndex:                                                                                                       \
  {                                                                                                                    \
    if (theArity == 0)                                                                                                 \
    {                                                                                                                  \
      theClass anError;                                                                                                \
      theUse(static_cast<Standard_Failure&>(anError));                                                                 \
    }                                                                                                                  \
    else if (theArity == 1)                                                                                            \
    {                                                                                                                  \
      theClass anError(theMessage);                                                                                    \
      theUse(static_cast<Standard_Failure&>(anError));                                                                 \
    }                                                                                                                  \
    else                                                                                                               \
    {                                                                                                                  \
      theClass anError(theMessage, theStack);                                                                          \
      theUse(static_cast<Standard_Failure&>(anError));                                                                 \
    }                                                                                                                  \
    return;                                                                                                            \
  }
  switch (theKind)
  {
    CMP_FAILURE_KIND(0, Standard_Failure)
    CMP_FAILURE_KIND(1, Standard_DomainError)
    CMP_FAILURE_KIND(2, Standard_ConstructionError)
    CMP_FAILURE_KIND(3, Standard_RangeError)
    CMP_FAILURE_KIND(4, Standard_OutOfRange)
    CMP_FAILURE_KIND(5, Standard_NullValue)
    CMP_FAILURE_KIND(6, Standard_NumericError)
  default:
    CMP_FAILURE_KIND(7, gp_VectorWithNullMagnitude)
  }
#undef CMP_FAILURE_KIND
}

//! Calls the static Raise of the class chosen by theKind, with a C string or a stream.
static void raiseKind(const int theKind, const bool theUseStream, const char* theMessage)
{
  Standard_SStream aStream;
  aStream << (theMessage != nullptr ? theMessage : "") << " #" << theKind;
  const char* aText = theMessage != nullptr ? theMessage : "";
#define CMP_RAISE_KIND(theIndex, theClass)                                                                             \
  case theIndex:                                                                                                       \
    if (theUseStream)                                                                                                  \
    {                                                                                                                  \
      theClass::Raise(aStream);                                                                                        \
    }                                                                                                                  \
    else                                                                                                               \
    {                                                                                                                  \
      theClass::Raise(aText);                                                                                          \
    }                                                                                                                  \
    return;
  switch (theKind)
  {
    CMP_RAISE_KIND(0, Standard_Failure)
    CMP_RAISE_KIND(1, Standard_DomainError)
    CMP_RAISE_KIND(2, Standard_ConstructionError)
    CMP_RAISE_KIND(3, Standard_RangeError)
    CMP_RAISE_KIND(4, Standard_OutOfRange)
    CMP_RAISE_KIND(5, Standard_NullValue)
    CMP_RAISE_KIND(6, Standard_NumericError)
  default:
    CMP_RAISE_KIND(7, gp_VectorWithNullMagnitude)
  }
#undef CMP_RAISE_KIND
}

//! Print's text without the object address it starts with ("0x... : Class: message").
static std::string printedWithoutAddress(const Standard_Failure& theFailure)
{
  std::stringstream aStream;
  theFailure.Print(aStream);
  const std::string aText = aStream.str();
  const std::string::size_type aSeparator = aText.find(" : ");
  return aSeparator == std::string::npos ? "(no address separator) " + aText : aText.substr(aSeparator + 3);
}

//! The dynamic class, both texts, and which of OCCT's classes it is a kind of.
static void emitFailure(cmp::Out& out, const Standard_Failure& theFailure)
{
  out.text(exceptionName(typeid(theFailure)));
  const char* aMessage = theFailure.GetMessageString();
  out.put(aMessage != nullptr);
  out.text(aMessage != nullptr ? aMessage : "(null)");
  const char* aStack = theFailure.GetStackString();
  out.put(aStack != nullptr);
  out.text(aStack != nullptr ? aStack : "(null)");
  out.put(dynamic_cast<const Standard_DomainError*>(&theFailure) != nullptr);
  out.put(dynamic_cast<const Standard_ConstructionError*>(&theFailure) != nullptr);
  out.put(dynamic_cast<const Standard_RangeError*>(&theFailure) != nullptr);
  out.put(dynamic_cast<const Standard_OutOfRange*>(&theFailure) != nullptr);
  out.put(dynamic_cast<const Standard_NullValue*>(&theFailure) != nullptr);
  out.put(dynamic_cast<const Standard_NumericError*>(&theFailure) != nullptr);
  out.put(dynamic_cast<const gp_VectorWithNullMagnitude*>(&theFailure) != nullptr);
}

//! Throws a copy of the failure as its own class and reports which handlers, tried from the most
//! derived down, take it: the position of the first handler that matched.
static int firstCatchingHandler(const Standard_Failure& theFailure)
{
  try
  {
    const_cast<Standard_Failure&>(theFailure).Reraise();
  }
  catch (const gp_VectorWithNullMagnitude&)
  {
    return 7;
  }
  catch (const Standard_OutOfRange&)
  {
    return 4;
  }
  catch (const Standard_NullValue&)
  {
    return 5;
  }
  catch (const Standard_RangeError&)
  {
    return 3;
  }
  catch (const Standard_ConstructionError&)
  {
    return 2;
  }
  catch (const Standard_DomainError&)
  {
    return 1;
  }
  catch (const Standard_NumericError&)
  {
    return 6;
  }
  catch (const Standard_Failure&)
  {
    return 0;
  }
  catch (...)
  {
    return -1;
  }
  return -2;
}

// ---------------------------------------------------------------- construction and texts

CMP_CASE_N(Standard_Failure, "Standard_Failure()", every_class, 64)
{
  withFailure(in.pick(8), 0, nullptr, nullptr, [&](Standard_Failure& theFailure) { emitFailure(out, theFailure); });
}

CMP_CASE_N(Standard_Failure, "Standard_Failure(Standard_CString)", every_class, 200)
{
  const int aKind = in.pick(8);
  const char* aMessage = failureMessage(in);
  withFailure(aKind, 1, aMessage, nullptr, [&](Standard_Failure& theFailure) { emitFailure(out, theFailure); });
}

CMP_CASE_N(Standard_Failure, "Standard_Failure(Standard_CString, Standard_CString)", every_class, 200)
{
  const int aKind = in.pick(8);
  const char* aMessage = failureMessage(in);
  const char* aStack = failureMessage(in);
  withFailure(aKind, 2, aMessage, aStack, [&](Standard_Failure& theFailure) { emitFailure(out, theFailure); });
}

CMP_CASE_N(Standard_Failure, "Standard_Failure(Standard_Failure)", every_class, 200)
{
  const int aKind = in.pick(8);
  const char* aMessage = failureMessage(in);
  const char* aStack = failureMessage(in);
  withFailure(aKind, 2, aMessage, aStack,
              [&](Standard_Failure& theFailure)
              {
                // the copy is a Standard_Failure (sliced); changing the original afterwards leaves it alone
                const Standard_Failure aCopy(theFailure);
                theFailure.SetMessageString("changed");
                emitFailure(out, aCopy);
              });
}

// Standard_Failure::operator= is declared in OCCT's header but not exported by TKernel 7.6.3, so a
// program calling it does not link: nothing to compare. The id is covered by a case that only
// records that fact on both sides.
CMP_CASE_N(Standard_Failure, "operator=(Standard_Failure)", not_in_tkernel, 1)
{
  (void)in;
  out.text("Standard_Failure::operator= is not exported by OCCT 7.6.3's TKernel");
}

CMP_CASE_N(Standard_Failure, "GetMessageString() const", every_class, 200)
{
  const int aKind = in.pick(8);
  const char* aMessage = failureMessage(in);
  withFailure(aKind, 1 + in.pick(2), aMessage, "stack",
              [&](Standard_Failure& theFailure)
              {
                const char* aText = theFailure.GetMessageString();
                out.put(aText != nullptr);
                out.text(aText != nullptr ? aText : "(null)");
              });
}

CMP_CASE_N(Standard_Failure, "SetMessageString(Standard_CString)", every_class, 200)
{
  const int aKind = in.pick(8);
  const char* aFirst = failureMessage(in);
  const char* aSecond = failureMessage(in);
  withFailure(aKind, 1, aFirst, nullptr,
              [&](Standard_Failure& theFailure)
              {
                theFailure.SetMessageString(aSecond);
                emitFailure(out, theFailure);
              });
}

CMP_CASE_N(Standard_Failure, "GetStackString() const", every_class, 200)
{
  const int aKind = in.pick(8);
  const char* aStack = failureMessage(in);
  withFailure(aKind, in.pick(3), "message", aStack,
              [&](Standard_Failure& theFailure)
              {
                const char* aText = theFailure.GetStackString();
                out.put(aText != nullptr);
                out.text(aText != nullptr ? aText : "(null)");
              });
}

CMP_CASE_N(Standard_Failure, "SetStackString(Standard_CString)", every_class, 200)
{
  const int aKind = in.pick(8);
  const char* aStack = failureMessage(in);
  withFailure(aKind, 2, "message", "first stack",
              [&](Standard_Failure& theFailure)
              {
                theFailure.SetStackString(aStack);
                emitFailure(out, theFailure);
              });
}

CMP_CASE_N(Standard_Failure, "Print(Standard_OStream) const", every_class, 200)
{
  const int aKind = in.pick(8);
  const char* aMessage = failureMessage(in);
  withFailure(aKind, in.pick(3), aMessage, "stack",
              [&](Standard_Failure& theFailure) { out.text(printedWithoutAddress(theFailure)); });
}

CMP_CASE_N(Standard_Failure, "operator<<(Standard_OStream, Standard_Failure)", every_class, 200)
{
  const int aKind = in.pick(8);
  const char* aMessage = failureMessage(in);
  withFailure(aKind, 1, aMessage, nullptr,
              [&](Standard_Failure& theFailure)
              {
                std::stringstream aStream;
                aStream << theFailure << "|";
                const std::string aText = aStream.str();
                const std::string::size_type aSeparator = aText.find(" : ");
                out.text(aSeparator == std::string::npos ? aText : aText.substr(aSeparator + 3));
              });
}

// ---------------------------------------------------------------- throwing

CMP_CASE_N(Standard_Failure, "Raise(Standard_CString)", every_class, 200)
{
  // escapes: the harness compares the class; the message is emitted by catching and rethrowing
  const int aKind = in.pick(8);
  const char* aMessage = failureMessage(in);
  try
  {
    raiseKind(aKind, false, aMessage);
  }
  catch (const Standard_Failure& theFailure)
  {
    emitFailure(out, theFailure);
    throw;
  }
}

CMP_CASE_N(Standard_Failure, "Raise(Standard_SStream)", every_class, 200)
{
  const int aKind = in.pick(8);
  const char* aMessage = failureMessage(in);
  try
  {
    raiseKind(aKind, true, aMessage);
  }
  catch (const Standard_Failure& theFailure)
  {
    emitFailure(out, theFailure);
    throw;
  }
}

CMP_CASE_N(Standard_Failure, "Reraise()", every_class, 200)
{
  const int aKind = in.pick(8);
  const char* aMessage = failureMessage(in);
  const bool isRethrown = in.flag();
  withFailure(aKind, 1, aMessage, nullptr,
              [&](Standard_Failure& theFailure)
              {
                out.put(firstCatchingHandler(theFailure));
                if (isRethrown)
                {
                  theFailure.Reraise(); // through the base reference: still the most derived class
                }
              });
}

CMP_CASE_N(Standard_Failure, "Reraise()", sliced_copy, 64)
{
  // a Standard_Failure copied from a derived one is only a Standard_Failure
  const int aKind = in.pick(8);
  withFailure(aKind, 1, "m", nullptr,
              [&](Standard_Failure& theFailure)
              {
                Standard_Failure aCopy(theFailure);
                aCopy.Reraise();
              });
}

CMP_CASE_N(Standard_Failure, "Reraise(Standard_CString)", every_class, 200)
{
  const int aKind = in.pick(8);
  const char* aFirst = failureMessage(in);
  const char* aSecond = failureMessage(in);
  withFailure(aKind, 1, aFirst, nullptr,
              [&](Standard_Failure& theFailure)
              {
                try
                {
                  theFailure.Reraise(aSecond);
                }
                catch (const Standard_Failure& theCaught)
                {
                  emitFailure(out, theCaught);
                  throw;
                }
              });
}

CMP_CASE_N(Standard_Failure, "Reraise(Standard_SStream)", every_class, 200)
{
  const int aKind = in.pick(8);
  const char* aFirst = failureMessage(in);
  const char* aSecond = failureMessage(in);
  withFailure(aKind, 1, aFirst, nullptr,
              [&](Standard_Failure& theFailure)
              {
                Standard_SStream aReason;
                aReason << "reason: " << (aSecond != nullptr ? aSecond : "") << ' ' << aKind;
                try
                {
                  theFailure.Reraise(aReason);
                }
                catch (const Standard_Failure& theCaught)
                {
                  emitFailure(out, theCaught);
                  throw;
                }
              });
}

CMP_CASE_N(Standard_Failure, "Jump()", every_class, 16)
{
  // OCCT's Jump does not throw on Linux: it reports on stderr and ends the process. So it runs in a
  // child process; its exit status and what it wrote are compared (43: it threw, 42: it returned).
  const int aKind = in.pick(8);
  const char* aMessage = failureMessage(in);
  int aPipe[2];
  if (pipe(aPipe) != 0)
  {
    out.text("pipe failed");
    return;
  }
  std::fflush(nullptr);
  const pid_t aChild = fork();
  if (aChild == 0)
  {
    close(aPipe[0]);
    dup2(aPipe[1], 1);
    dup2(aPipe[1], 2);
    try
    {
      withFailure(aKind, 1, aMessage, nullptr, [](Standard_Failure& theFailure) { theFailure.Jump(); });
    }
    catch (...)
    {
      _exit(43);
    }
    _exit(42);
  }
  close(aPipe[1]);
  std::string aText;
  char aBuffer[256];
  ssize_t aCount = 0;
  while ((aCount = read(aPipe[0], aBuffer, sizeof(aBuffer))) > 0)
  {
    aText.append(aBuffer, static_cast<size_t>(aCount));
  }
  close(aPipe[0]);
  int aStatus = 0;
  waitpid(aChild, &aStatus, 0);
  out.put(WIFEXITED(aStatus) ? WEXITSTATUS(aStatus) : -WTERMSIG(aStatus));
  out.text(aText);
}

// ---------------------------------------------------------------- stack trace length

CMP_CASE_N(Standard_Failure, "DefaultStackTraceLength()", constant, 1)
{
  (void)in;
  out.put(Standard_Failure::DefaultStackTraceLength());
}

CMP_CASE_N(Standard_Failure, "SetDefaultStackTraceLength(Standard_Integer)", random, 8)
{
  // Set, read back, restore 0 (with a length above 0 OCCT records a backtrace in every new failure,
  // whose text cannot match; the stack string of a failure built meanwhile is therefore not emitted).
  const int aLength = in.pick(3) == 0 ? 0 : in.pick(10);
  Standard_Failure::SetDefaultStackTraceLength(aLength);
  const int aReadBack = Standard_Failure::DefaultStackTraceLength();
  const Standard_RangeError anError("m");
  const char* aStack = anError.GetStackString();
  const bool hasStack = aStack != nullptr && aStack[0] != '\0';
  Standard_Failure::SetDefaultStackTraceLength(0);
  out.put(aReadBack);
  out.put(hasStack);
}

CMP_SIDE_END
