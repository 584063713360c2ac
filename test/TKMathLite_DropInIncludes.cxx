// TKMath-lite: OCCT user code that leans on what OCCT's headers bring along builds unchanged, with no define.
//
// Only gp and Standard headers are included, as in much OCCT code; std::cout, std::string, std::ostringstream,
// std::setprecision, std::ifstream, std::sqrt, sqrt, std::strlen and M_PI all come with them, as they do with
// OCCT's headers. The same file is built against OCCT (compare/CMakeLists.txt) and both programs must print
// the same text.
#include <gp_Ax1.hxx>
#include <gp_Dir.hxx>
#include <gp_Trsf.hxx>
#include <Precision.hxx>
#include <Standard_ConstructionError.hxx>

int main(int theArgc, char** theArgv)
{
  gp_Trsf aTrsf;
  aTrsf.SetRotation(gp_Ax1(gp_Pnt(0.0, 0.0, 0.0), gp_Dir(0.0, 0.0, 1.0)), M_PI / 3.0);
  const gp_Pnt aPoint = gp_Pnt(2.0, 0.0, 0.0).Transformed(aTrsf);

  // The C and C++ spellings of the math functions, both visible.
  const double aRadius = std::sqrt(aPoint.X() * aPoint.X() + aPoint.Y() * aPoint.Y());
  const double aRadiusC = sqrt(aPoint.SquareDistance(gp_Pnt(0.0, 0.0, 0.0)));
  const double anAngle = std::atan2(aPoint.Y(), aPoint.X());

  std::ostringstream aText;
  aText << std::setprecision(17) << "radius " << aRadius << " " << aRadiusC << " angle " << anAngle * 180.0 / M_PI;
  const std::string aLine = aText.str();
  std::cout << aLine << std::endl;

  // A normalised direction, as OCCT's own unit tests check it.
  const gp_Dir aDir(3.0, 4.0, 12.0);
  std::cout << std::setprecision(17) << "dir " << aDir.X() << " " << aDir.Y() << " " << aDir.Z() << " unit "
            << (std::abs(std::sqrt(aDir.XYZ().SquareModulus()) - 1.0) < Precision::Confusion()) << std::endl;

  try
  {
    gp_Dir aNull(0.0, 0.0, 0.0);
    std::cout << "no exception " << aNull.X() << std::endl;
  }
  catch (const Standard_ConstructionError& anError)
  {
    std::cout << "null direction refused: " << (std::strlen(anError.GetMessageString()) > 0 ? "with" : "without")
              << " a message" << std::endl;
  }

  // A file stream, opened on this program itself: it exists and is not empty.
  std::ifstream aSelf(theArgc > 0 ? theArgv[0] : "", std::ios::binary);
  std::cout << "file stream " << (aSelf.good() && aSelf.get() != EOF ? "reads" : "fails") << std::endl;
  return aRadius > 1.0 ? 0 : 1;
}
