/* TKMath-lite: limits of the primitive types, as the Standard layer exposes them. */
#ifndef TKMathLite_Standard_values_h
#define TKMathLite_Standard_values_h
#include <limits.h>
#include <float.h>
#ifndef BITSPERBYTE
#define BITSPERBYTE CHAR_BIT
#endif
#ifndef BITS
#define BITS(type) (BITSPERBYTE * sizeof(type))
#endif
#endif
