// TKMath-lite: Standard_IStream.
#ifndef TKMathLite_Standard_IStream_hxx
#define TKMathLite_Standard_IStream_hxx
#include "Standard_Macro.hxx"
#include "Standard_Stream.hxx"
#include "Standard_TypeDef.hxx"
TKMATHLITE_NS_BEGIN
typedef std::istream Standard_IStream;
TKMATHLITE_NS_END
#endif
