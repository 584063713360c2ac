// TKMath-lite: the standard streams the Standard layer builds on.
#ifndef TKMathLite_Standard_Stream_hxx
#define TKMathLite_Standard_Stream_hxx
#include "Standard_Macro.hxx"
#if !defined(TKMATHLITE_LIGHT_HEADERS)
#include <iostream>
#include <iomanip>
#include <fstream>
#else
#include <iosfwd>
#endif
#endif
