// TKMath-lite: Standard_SStream, the string stream that InitFromJson reads.
#ifndef TKMathLite_Standard_SStream_hxx
#define TKMathLite_Standard_SStream_hxx
#include <sstream>
#include "Standard_Stream.hxx"
#include "Standard_TypeDef.hxx"
TKMATHLITE_NS_BEGIN
typedef std::stringstream Standard_SStream;
TKMATHLITE_NS_END
#endif
