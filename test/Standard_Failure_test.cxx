// Unit tests of the exception classes: hierarchy, messages, Raise and Reraise.

#include <Standard_ConstructionError.hxx>
#include <Standard_DomainError.hxx>
#include <Standard_Failure.hxx>
#include <Standard_NullValue.hxx>
#include <Standard_NumericError.hxx>
#include <Standard_OutOfRange.hxx>
#include <Standard_RangeError.hxx>
#include <gp_VectorWithNullMagnitude.hxx>

#include <gtest/gtest.h>

#include <cstring>
#include <sstream>
#include <type_traits>

TEST(Standard_Failure, HierarchyIsOccts)
{
  EXPECT_TRUE((std::is_base_of<Standard_Transient, Standard_Failure>::value));
  EXPECT_TRUE((std::is_base_of<Standard_Failure, Standard_DomainError>::value));
  EXPECT_TRUE((std::is_base_of<Standard_DomainError, Standard_ConstructionError>::value));
  EXPECT_TRUE((std::is_base_of<Standard_DomainError, Standard_RangeError>::value));
  EXPECT_TRUE((std::is_base_of<Standard_RangeError, Standard_OutOfRange>::value));
  EXPECT_TRUE((std::is_base_of<Standard_RangeError, Standard_NullValue>::value));
  EXPECT_TRUE((std::is_base_of<Standard_Failure, Standard_NumericError>::value));
  EXPECT_FALSE((std::is_base_of<Standard_DomainError, Standard_NumericError>::value));
  EXPECT_TRUE((std::is_base_of<Standard_DomainError, gp_VectorWithNullMagnitude>::value));
}

TEST(Standard_Failure, MessageIsNeverNull)
{
  const Standard_Failure aDefault;
  ASSERT_NE(aDefault.GetMessageString(), nullptr);
  EXPECT_STREQ(aDefault.GetMessageString(), "");
  const Standard_Failure aNull(static_cast<const char*>(nullptr));
  EXPECT_STREQ(aNull.GetMessageString(), "");
  const Standard_OutOfRange aGiven("index 4");
  EXPECT_STREQ(aGiven.GetMessageString(), "index 4");
  EXPECT_STREQ(aGiven.GetStackString(), "");
}

TEST(Standard_Failure, CopyKeepsMessageAndStack)
{
  Standard_Failure anOriginal("what", "where");
  const Standard_Failure aCopy(anOriginal);
  anOriginal.SetMessageString("changed");
  EXPECT_STREQ(aCopy.GetMessageString(), "what");
  EXPECT_STREQ(aCopy.GetStackString(), "where");
  Standard_Failure anAssigned;
  anAssigned = aCopy;
  EXPECT_STREQ(anAssigned.GetMessageString(), "what");
}

TEST(Standard_Failure, RaiseThrowsTheNamedClassWithItsMessage)
{
  try
  {
    Standard_NullValue::Raise("null");
    FAIL() << "Raise returned";
  }
  catch (const Standard_NullValue& theError)
  {
    EXPECT_STREQ(theError.GetMessageString(), "null");
  }
  EXPECT_THROW(Standard_Failure::Raise("x"), Standard_Failure);
  std::stringstream aReason;
  aReason << "reason " << 42;
  try
  {
    Standard_ConstructionError::Raise(aReason);
    FAIL() << "Raise returned";
  }
  catch (const Standard_ConstructionError& theError)
  {
    EXPECT_STREQ(theError.GetMessageString(), "reason 42");
  }
}

TEST(Standard_Failure, ReraiseKeepsTheDynamicClass)
{
  Standard_OutOfRange anError("first");
  Standard_Failure& aBase = anError;
  try
  {
    aBase.Reraise("second");
    FAIL() << "Reraise returned";
  }
  catch (const Standard_OutOfRange& theError)
  {
    EXPECT_STREQ(theError.GetMessageString(), "second");
  }
}

TEST(Standard_Failure, PrintNamesTheClassAndTheMessage)
{
  std::ostringstream aText;
  aText << Standard_RangeError("too big");
  EXPECT_NE(aText.str().find(" : Standard_RangeError: too big"), std::string::npos) << aText.str();
  std::ostringstream aBare;
  Standard_Failure().Print(aBare);
  const std::string aBareText = aBare.str();
  EXPECT_EQ(aBareText.substr(aBareText.size() - std::strlen(" : Standard_Failure")), " : Standard_Failure");
}

TEST(Standard_Failure, RaiseIfMacrosThrowWhenTheConditionHolds)
{
  const int anIndex = 4;
  EXPECT_THROW({Standard_OutOfRange_Raise_if(anIndex > 3, "index")}, Standard_OutOfRange);
  EXPECT_NO_THROW({Standard_OutOfRange_Raise_if(anIndex > 5, "index")});
  EXPECT_THROW({Standard_ConstructionError_Raise_if(true, "c")}, Standard_ConstructionError);
  EXPECT_THROW({Standard_NullValue_Raise_if(true, "n")}, Standard_NullValue);
  EXPECT_THROW({Standard_NumericError_Raise_if(true, "n")}, Standard_NumericError);
  EXPECT_THROW({Standard_RangeError_Raise_if(true, "r")}, Standard_RangeError);
  EXPECT_THROW({Standard_DomainError_Raise_if(true, "d")}, Standard_DomainError);
  EXPECT_THROW({gp_VectorWithNullMagnitude_Raise_if(true, "v")}, gp_VectorWithNullMagnitude);
}

TEST(Standard_Failure, JumpReportsAndEndsTheProcess)
{
  Standard_NumericError anError("bad value");
  EXPECT_EXIT(anError.Jump(), testing::ExitedWithCode(1),
              "no catch was found\\.\n\t\\.\\.\\. The exception is:bad value");
}

TEST(Standard_Failure, StackLengthAddsABacktraceToNewFailures)
{
  ASSERT_EQ(Standard_Failure::DefaultStackTraceLength(), 0);
  Standard_Failure::SetDefaultStackTraceLength(4);
  const Standard_RangeError aTraced("traced");
  Standard_Failure::SetDefaultStackTraceLength(0);
  const Standard_RangeError aPlain("plain");
  EXPECT_EQ(std::string(aTraced.GetStackString()).rfind("\n==Backtrace==", 0), 0u) << aTraced.GetStackString();
  EXPECT_STREQ(aPlain.GetStackString(), "");
  std::ostringstream aText;
  aTraced.Print(aText);
  EXPECT_NE(aText.str().find(": traced\n==Backtrace=="), std::string::npos) << aText.str();
}
