// TKMath-lite unit tests: Standard_math.hxx, the C math library and its M_ constants.
//
// Our header comes first, in its light mode (no <math.h>), so that its M_ constants are the ones defined here;
// they are read, dropped, and glibc's <math.h> then defines its own, which must have the same values.
#define TKMATHLITE_LIGHT_HEADERS
#include <Standard_math.hxx>
#undef TKMATHLITE_LIGHT_HEADERS

namespace
{
const double THE_OURS[] = {M_E,    M_LOG2E, M_LOG10E, M_LN2,      M_LN10,  M_PI,     M_PI_2,
                           M_PI_4, M_1_PI,  M_2_PI,   M_2_SQRTPI, M_SQRT2, M_SQRT1_2};
}

#undef M_E
#undef M_LOG2E
#undef M_LOG10E
#undef M_LN2
#undef M_LN10
#undef M_PI
#undef M_PI_2
#undef M_PI_4
#undef M_1_PI
#undef M_2_PI
#undef M_2_SQRTPI
#undef M_SQRT2
#undef M_SQRT1_2
#include <math.h>

#include <gtest/gtest.h>

#include "TestUlp.hxx"

namespace
{

TEST(Standard_math, MathConstantsAreGlibcs)
{
  const double aGlibc[] = {M_E,    M_LOG2E, M_LOG10E, M_LN2,      M_LN10,  M_PI,     M_PI_2,
                           M_PI_4, M_1_PI,  M_2_PI,   M_2_SQRTPI, M_SQRT2, M_SQRT1_2};
  static_assert(sizeof(aGlibc) == sizeof(THE_OURS), "one value each");
  for (size_t i = 0; i < sizeof(aGlibc) / sizeof(aGlibc[0]); ++i)
  {
    EXPECT_SAME_BITS(THE_OURS[i], aGlibc[i]) << "constant #" << i;
  }
}

} // namespace
