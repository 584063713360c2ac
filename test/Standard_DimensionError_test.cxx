// TKMath-lite unit tests: Standard_DimensionError and Standard_DimensionMismatch (no OCCT involved).

#include <Standard_DimensionError.hxx>
#include <Standard_DimensionMismatch.hxx>

#include <gtest/gtest.h>

#include <cstring>

TEST(Standard_DimensionErrorTest, Hierarchy)
{
  try
  {
    Standard_DimensionMismatch::Raise("lengths differ");
    FAIL() << "Raise returned";
  }
  catch (const Standard_DimensionError& theError)
  {
    EXPECT_STREQ("lengths differ", theError.GetMessageString());
    EXPECT_NE(nullptr, dynamic_cast<const Standard_DimensionMismatch*>(&theError));
  }
  EXPECT_THROW(Standard_DimensionError::Raise(""), Standard_DomainError);
}

TEST(Standard_DimensionErrorTest, RaiseIfMacros)
{
  EXPECT_THROW({Standard_DimensionError_Raise_if(true, "x")}, Standard_DimensionError);
  EXPECT_THROW({Standard_DimensionMismatch_Raise_if(true, "x")}, Standard_DimensionMismatch);
  EXPECT_NO_THROW({Standard_DimensionMismatch_Raise_if(false, "x")});
}
