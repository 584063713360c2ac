// TKMath-lite: the C math library with its constants (M_PI, M_PI_2, ...) visible.
#ifndef TKMathLite_Standard_math_hxx
#define TKMathLite_Standard_math_hxx
#include "Standard_Macro.hxx"
#ifndef _USE_MATH_DEFINES
#define _USE_MATH_DEFINES
#endif
#include <math.h>
#endif
