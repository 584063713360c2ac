// TKMath-lite: Standard_SStream, the string stream that InitFromJson reads.
#ifndef TKMathLite_Standard_SStream_hxx
#define TKMathLite_Standard_SStream_hxx
#include "Standard_Stream.hxx"
#include "Standard_TypeDef.hxx"
#if !defined(TKMATHLITE_LIGHT_HEADERS)
#include <sstream>
#endif
TKMATHLITE_NS_BEGIN
typedef std::stringstream Standard_SStream;
TKMATHLITE_NS_END
#endif
