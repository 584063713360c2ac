// TKMath-lite: out-of-line members of gp_Pln (the two constructors, mirrors, JSON).
#include "gp_Pln.hxx"

#include <sstream>
#include <string>

#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Ax3.hxx"
#include "gp_Dir.hxx"
#include "gp_Pnt.hxx"
#include "TKMathLite_Json.hxx"

TKMATHLITE_NS_BEGIN

namespace
{
//! Which component of a normal (theA, theB, theC) is the smallest in magnitude, with the same tests,
//! in the same order, as gp_Ax2(P, V) uses to pick its X direction; NaN falls through to the third case.
enum class SmallestComponent
{
  B, //!< |B| <= |A| and |B| <= |C|
  A, //!< otherwise |A| <= |B| and |A| <= |C|
  C  //!< everything else
};

Standard_Real magnitude(const Standard_Real theValue) { return theValue < 0 ? -theValue : theValue; }

SmallestComponent smallestComponent(const Standard_Real theA, const Standard_Real theB, const Standard_Real theC)
{
  const Standard_Real anA = magnitude(theA);
  const Standard_Real aB = magnitude(theB);
  const Standard_Real aC = magnitude(theC);
  if (aB <= anA && aB <= aC)
  {
    return SmallestComponent::B;
  }
  if (anA <= aB && anA <= aC)
  {
    return SmallestComponent::A;
  }
  return SmallestComponent::C;
}
} // namespace

gp_Pln::gp_Pln(const gp_Pnt& theP, const gp_Dir& theV)
{
  const Standard_Real anA = theV.X();
  const Standard_Real aB = theV.Y();
  const Standard_Real aC = theV.Z();
  // An X direction normal to theV, built from its two larger components.
  gp_Dir anX;
  switch (smallestComponent(anA, aB, aC))
  {
  case SmallestComponent::B:
    anX = magnitude(anA) > magnitude(aC) ? gp_Dir(-aC, 0., anA) : gp_Dir(aC, 0., -anA);
    break;
  case SmallestComponent::A:
    anX = magnitude(aB) > magnitude(aC) ? gp_Dir(0., -aC, aB) : gp_Dir(0., aC, -aB);
    break;
  case SmallestComponent::C:
    anX = magnitude(anA) > magnitude(aB) ? gp_Dir(-aB, anA, 0.) : gp_Dir(aB, -anA, 0.);
    break;
  }
  pos = gp_Ax3(theP, theV, anX);
}

gp_Pln::gp_Pln(const Standard_Real theA, const Standard_Real theB, const Standard_Real theC, const Standard_Real theD)
{
  const gp_Dir aNormal(theA, theB, theC);
  // X as in the constructor from a point and a normal, but from the raw coefficients; the origin is
  // where the plane crosses the coordinate axis of the larger of the two coefficients X is built from.
  gp_Pnt anOrigin(0., 0., 0.);
  gp_Dir anX;
  switch (smallestComponent(theA, theB, theC))
  {
  case SmallestComponent::B:
    if (magnitude(theA) > magnitude(theC))
    {
      anOrigin.SetX(-theD / theA);
      anX = gp_Dir(-theC, 0., theA);
    }
    else
    {
      anOrigin.SetZ(-theD / theC);
      anX = gp_Dir(theC, 0., -theA);
    }
    break;
  case SmallestComponent::A:
    if (magnitude(theB) > magnitude(theC))
    {
      anOrigin.SetY(-theD / theB);
      anX = gp_Dir(0., -theC, theB);
    }
    else
    {
      anOrigin.SetZ(-theD / theC);
      anX = gp_Dir(0., theC, -theB);
    }
    break;
  case SmallestComponent::C:
    if (magnitude(theA) > magnitude(theB))
    {
      anOrigin.SetX(-theD / theA);
      anX = gp_Dir(-theB, theA, 0.);
    }
    else
    {
      anOrigin.SetY(-theD / theB);
      anX = gp_Dir(theB, -theA, 0.);
    }
    break;
  }
  pos = gp_Ax3(anOrigin, aNormal, anX);
}

void gp_Pln::Mirror(const gp_Pnt& theP) { pos.Mirror(theP); }

gp_Pln gp_Pln::Mirrored(const gp_Pnt& theP) const
{
  gp_Pln aCopy = *this;
  aCopy.pos.Mirror(theP);
  return aCopy;
}

void gp_Pln::Mirror(const gp_Ax1& theA1) { pos.Mirror(theA1); }

gp_Pln gp_Pln::Mirrored(const gp_Ax1& theA1) const
{
  gp_Pln aCopy = *this;
  aCopy.pos.Mirror(theA1);
  return aCopy;
}

void gp_Pln::Mirror(const gp_Ax2& theA2) { pos.Mirror(theA2); }

gp_Pln gp_Pln::Mirrored(const gp_Ax2& theA2) const
{
  gp_Pln aCopy = *this;
  aCopy.pos.Mirror(theA2);
  return aCopy;
}

void gp_Pln::DumpJson(Standard_OStream& theOStream, Standard_Integer theDepth) const
{
  if (theDepth == 0)
  {
    return;
  }
  // The frame goes through a stream of its own (default formatting), then in as one nested record.
  // The nested depth wraps around at INT_MIN as the reference's int arithmetic does on this target.
  const Standard_Integer aNestedDepth = static_cast<Standard_Integer>(static_cast<unsigned int>(theDepth) - 1u);
  std::stringstream aNested;
  pos.DumpJson(aNested, aNestedDepth);
  const std::string aNestedText = TKMathLite_Json::Text(aNested);
  TKMathLite_Json::AddValuesSeparator(theOStream);
  theOStream << "\"";
  theOStream << "pos";
  theOStream << "\": {";
  theOStream << aNestedText.c_str();
  theOStream << "}";
}

TKMATHLITE_NS_END
