// TKMath-lite: Standard_OStream, the output stream type of DumpJson and Print.
#ifndef TKMathLite_Standard_OStream_hxx
#define TKMathLite_Standard_OStream_hxx
#include "Standard_Stream.hxx"
#include "Standard_TypeDef.hxx"
TKMATHLITE_NS_BEGIN
typedef std::ostream Standard_OStream;
TKMATHLITE_NS_END
#endif
