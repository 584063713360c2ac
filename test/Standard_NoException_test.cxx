// The *_Raise_if macros honour No_Exception as OCCT's do: defined before the headers, every check in
// header-inline code disappears from this translation unit.
#define No_Exception
#include <Standard_ConstructionError.hxx>
#include <Standard_OutOfRange.hxx>

#include <gtest/gtest.h>

TEST(Standard_NoException, RaiseIfExpandsToNothing)
{
  int aReached = 0;
  Standard_OutOfRange_Raise_if(true, "index")++ aReached;
  Standard_ConstructionError_Raise_if(true, "null")++ aReached;
  EXPECT_EQ(aReached, 2);
}

TEST(Standard_NoException, AlwaysRaiseIfStillThrows)
{
  EXPECT_THROW({Standard_OutOfRange_Always_Raise_if(true, "index")}, Standard_OutOfRange);
}
