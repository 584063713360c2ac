// TKMath-lite: with TKMATHLITE_OCCT_STD_INCLUDES, code that relied on OCCT's headers for the standard
// ones builds unchanged: only gp_Trsf.hxx is included, and std::cout, std::string, std::stringstream,
// sqrt and std::strlen come along, as they do with OCCT's headers.
#include <gp_Trsf.hxx>

int main()
{
  gp_Trsf aTrsf;
  aTrsf.SetTranslation(gp_Vec(3.0, 4.0, 0.0));
  const double aLength = sqrt(aTrsf.TranslationPart().SquareModulus());
  std::stringstream aText;
  aText << aLength;
  const std::string aWritten = aText.str();
  std::cout << "translation length " << aWritten << std::endl;
  return aWritten == "5" && std::strlen(aWritten.c_str()) == 1 ? 0 : 1;
}
