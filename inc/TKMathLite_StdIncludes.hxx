// TKMath-lite: the little of the C++ standard library that the public headers need.
//
// The gp headers name std::ostream and std::stringstream only in declarations (DumpJson, InitFromJson),
// so <iosfwd> is enough for them; their inline code calls the compiler's math builtins, which need no
// header at all. That keeps a file including gp_Trsf.hxx cheap to parse: <iostream>, <sstream>, <cmath>
// and <string> together cost about four times what the whole of OCCT's gp declarations cost.
//
// OCCT's headers bring those standard headers in along the way, and some user code leans on that
// (std::cout or sqrt() used after including only gp_Pnt.hxx). Such code builds unchanged with
// TKMATHLITE_OCCT_STD_INCLUDES defined (-DTKMATHLITE_OCCT_STD_INCLUDES): then this header includes the
// standard headers that OCCT 7.6.3's gp headers include directly.
#ifndef TKMathLite_TKMathLite_StdIncludes_hxx
#define TKMathLite_TKMathLite_StdIncludes_hxx

#include <iosfwd>
#include "Standard_Macro.hxx"

#ifdef TKMATHLITE_OCCT_STD_INCLUDES
#ifndef _USE_MATH_DEFINES
#define _USE_MATH_DEFINES
#endif
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <tuple>
#include <type_traits>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#endif

// The constants of POSIX <math.h> that OCCT code uses (M_PI above all), spelt exactly as glibc spells
// them, so that a later <math.h> redefines each one identically (which the preprocessor accepts).
#ifndef M_E
#define M_E 2.7182818284590452354
#endif
#ifndef M_LOG2E
#define M_LOG2E 1.4426950408889634074
#endif
#ifndef M_LOG10E
#define M_LOG10E 0.43429448190325182765
#endif
#ifndef M_LN2
#define M_LN2 0.69314718055994530942
#endif
#ifndef M_LN10
#define M_LN10 2.30258509299404568402
#endif
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#ifndef M_PI_2
#define M_PI_2 1.57079632679489661923
#endif
#ifndef M_PI_4
#define M_PI_4 0.78539816339744830962
#endif
#ifndef M_1_PI
#define M_1_PI 0.31830988618379067154
#endif
#ifndef M_2_PI
#define M_2_PI 0.63661977236758134308
#endif
#ifndef M_2_SQRTPI
#define M_2_SQRTPI 1.12837916709551257390
#endif
#ifndef M_SQRT2
#define M_SQRT2 1.41421356237309504880
#endif
#ifndef M_SQRT1_2
#define M_SQRT1_2 0.70710678118654752440
#endif

TKMATHLITE_NS_BEGIN
// The stream types of the Standard layer, as Standard_OStream.hxx, Standard_IStream.hxx and
// Standard_SStream.hxx also declare them (those headers include the full stream headers, for users).
typedef std::ostream Standard_OStream;
typedef std::istream Standard_IStream;
typedef std::stringstream Standard_SStream;
TKMATHLITE_NS_END

#endif
