// TKMath-lite unit tests: Standard_OutOfMemory.hxx and Standard_ProgramError.hxx: the message kept in the
// object's own buffer (1023 characters at most), Raise, Print, and the classes that catch it.
#include <Standard_OutOfMemory.hxx>
#include <Standard_ProgramError.hxx>

#include <gtest/gtest.h>

#include <cstring>
#include <sstream>
#include <string>

namespace
{

//! Characters a message keeps: the buffer less its terminating zero.
const size_t THE_MESSAGE_ROOM = 1023;

TEST(Standard_OutOfMemory, MessageDefaultsToEmpty)
{
  EXPECT_STREQ(Standard_OutOfMemory().GetMessageString(), "");
  EXPECT_STREQ(Standard_OutOfMemory(nullptr).GetMessageString(), "");
  EXPECT_STREQ(Standard_OutOfMemory("no memory").GetMessageString(), "no memory");
}

TEST(Standard_OutOfMemory, LongMessagesKeepTheirStart)
{
  std::string aLong(3000, ' ');
  for (size_t i = 0; i < aLong.size(); ++i)
  {
    aLong[i] = static_cast<char>('a' + i % 26);
  }
  Standard_OutOfMemory anError(aLong.c_str());
  EXPECT_EQ(std::string(anError.GetMessageString()), aLong.substr(0, THE_MESSAGE_ROOM));
  const std::string anExact(THE_MESSAGE_ROOM, 'q');
  anError.SetMessageString(anExact.c_str());
  EXPECT_EQ(std::string(anError.GetMessageString()), anExact);
  const Standard_OutOfMemory aCopy(anError);
  EXPECT_EQ(std::string(aCopy.GetMessageString()), anExact);
}

TEST(Standard_OutOfMemory, SetMessageStringReplacesTheText)
{
  Standard_OutOfMemory anError("first");
  const char* const aBuffer = anError.GetMessageString();
  anError.SetMessageString("second");
  EXPECT_STREQ(anError.GetMessageString(), "second");
  EXPECT_EQ(anError.GetMessageString(), aBuffer); // the same buffer, nothing allocated
  anError.SetMessageString(nullptr);
  EXPECT_STREQ(anError.GetMessageString(), "");
}

TEST(Standard_OutOfMemory, SetMessageStringFromItsOwnText)
{
  // moved intact, from the start or from further in (OCCT's overlapping strncpy gives what its C library gives)
  Standard_OutOfMemory anError("abcd");
  anError.SetMessageString(anError.GetMessageString());
  EXPECT_STREQ(anError.GetMessageString(), "abcd");
  anError.SetMessageString(anError.GetMessageString() + 1);
  EXPECT_STREQ(anError.GetMessageString(), "bcd");
}

TEST(Standard_OutOfMemory, RaiseThrowsItWithTheMessage)
{
  try
  {
    Standard_OutOfMemory::Raise("raised");
    FAIL() << "no exception";
  }
  catch (const Standard_OutOfMemory& theError)
  {
    EXPECT_STREQ(theError.GetMessageString(), "raised");
  }
  Standard_SStream aStream;
  aStream << "stream " << 42;
  try
  {
    Standard_OutOfMemory::Raise(aStream);
    FAIL() << "no exception";
  }
  catch (const Standard_OutOfMemory& theError)
  {
    EXPECT_STREQ(theError.GetMessageString(), "stream 42");
  }
  EXPECT_THROW(Standard_OutOfMemory::Raise(), Standard_OutOfMemory);
}

TEST(Standard_OutOfMemory, IsCaughtAsAProgramError)
{
  EXPECT_THROW(Standard_OutOfMemory::Raise("x"), Standard_ProgramError);
  EXPECT_THROW(Standard_OutOfMemory::Raise("x"), Standard_Failure);
  EXPECT_THROW(Standard_ProgramError::Raise("x"), Standard_Failure);
  try
  {
    Standard_OutOfMemory::Raise("x");
  }
  catch (Standard_Failure& theError)
  {
    // Reraise through the base keeps the most derived class
    EXPECT_THROW(theError.Reraise("again"), Standard_OutOfMemory);
  }
}

TEST(Standard_OutOfMemory, PrintShowsNoMessage)
{
  // the message lives in the class's own buffer, not in the one Print looks at
  std::ostringstream aText;
  Standard_OutOfMemory("hidden").Print(aText);
  const std::string aPrinted = aText.str();
  EXPECT_EQ(aPrinted.substr(aPrinted.find(" : ")), " : Standard_OutOfMemory");
}

TEST(Standard_OutOfMemory, PrintStartsWithOneAddressPerClass)
{
  std::ostringstream aFirst, aSecond, aThird;
  Standard_OutOfMemory("a").Print(aFirst);
  Standard_OutOfMemory("b").Print(aSecond);
  Standard_ProgramError("c").Print(aThird);
  const std::string anAddress = aFirst.str().substr(0, aFirst.str().find(" : "));
  EXPECT_EQ(aSecond.str().substr(0, aSecond.str().find(" : ")), anAddress);
  EXPECT_NE(aThird.str().substr(0, aThird.str().find(" : ")), anAddress);
  EXPECT_EQ(aThird.str().substr(aThird.str().find(" : ")), " : Standard_ProgramError: c");
}

TEST(Standard_OutOfMemory, RaiseIfMacroThrowsWhenTheConditionHolds)
{
  EXPECT_THROW({Standard_OutOfMemory_Raise_if(true, "m")}, Standard_OutOfMemory);
  EXPECT_NO_THROW({Standard_OutOfMemory_Raise_if(false, "m")});
  EXPECT_THROW({Standard_ProgramError_Raise_if(true, "m")}, Standard_ProgramError);
  EXPECT_NO_THROW({Standard_ProgramError_Raise_if(false, "m")});
}

} // namespace
