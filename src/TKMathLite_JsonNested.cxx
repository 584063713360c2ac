// TKMath-lite: the class-name field and the nested records of DumpJson.

#include "TKMathLite_JsonNested.hxx"

#include "TKMathLite_Json.hxx"

TKMATHLITE_NS_BEGIN

namespace TKMathLite_JsonNested
{

void DumpClassName(Standard_OStream& theOStream, const char* theName)
{
  TKMathLite_Json::AddValuesSeparator(theOStream);
  theOStream << "\"";
  theOStream << "className";
  theOStream << "\": \"";
  theOStream << theName;
  theOStream << "\"";
}

void DumpNested(Standard_OStream& theOStream, const char* theKey, const std::stringstream& theInner)
{
  // The text up to the first NUL, as a C string of the inner stream's whole text would give it.
  const std::string aText(theInner.str().c_str());
  TKMathLite_Json::AddValuesSeparator(theOStream);
  theOStream << "\"";
  theOStream << theKey;
  theOStream << "\": {";
  theOStream << aText;
  theOStream << "}";
}

} // namespace TKMathLite_JsonNested

TKMATHLITE_NS_END
