// TKMath-lite: the standard streams the Standard layer builds on.
#ifndef TKMathLite_Standard_Stream_hxx
#define TKMathLite_Standard_Stream_hxx
#include <fstream>
#include <iomanip>
#include <iostream>
#endif
