// TKMath-lite: out-of-line members of gp_Elips2d (the implicit equation, mirrors).
#include "gp_Elips2d.hxx"

#include "gp.hxx"
#include "gp_Ax22d.hxx"
#include "gp_Ax2d.hxx"
#include "gp_Pnt2d.hxx"
#include "gp_Trsf2d.hxx"

TKMATHLITE_NS_BEGIN

void gp_Elips2d::Coefficients(Standard_Real& theA, Standard_Real& theB, Standard_Real& theC, Standard_Real& theD,
                              Standard_Real& theE, Standard_Real& theF) const
{
  // A radius whose square is at most gp::Resolution() counts as null (up to about 1.5e-154).
  const Standard_Real aMinorSq = minorRadius * minorRadius;
  const Standard_Real aMajorSq = majorRadius * majorRadius;
  if (aMinorSq <= gp::Resolution() && aMajorSq <= gp::Resolution())
  {
    theF = theE = theD = theC = theB = theA = 0.0;
    return;
  }
  // Plane coordinates into the frame of the major axis: u = t11 x + t12 y + t13, v = t21 x + t22 y + t23.
  gp_Trsf2d aToLocal;
  aToLocal.SetTransformation(pos.XAxis());
  const Standard_Real t11 = aToLocal.Value(1, 1);
  const Standard_Real t12 = aToLocal.Value(1, 2);
  const Standard_Real t13 = aToLocal.Value(1, 3);
  if (aMinorSq <= gp::Resolution())
  {
    // A flat ellipse, the segment on the major axis: u^2 - a^2 = 0.
    theA = t11 * t11;
    theB = t12 * t12;
    theC = t11 * t12;
    theD = t11 * t13;
    theE = t12 * t13;
    theF = t13 * t13 - aMajorSq;
    return;
  }
  // u^2 / a^2 + v^2 / b^2 - 1 = 0, each quotient of the rounded product by the rounded square.
  const Standard_Real t21 = aToLocal.Value(2, 1);
  const Standard_Real t22 = aToLocal.Value(2, 2);
  const Standard_Real t23 = aToLocal.Value(2, 3);
  theA = (t11 * t11) / aMajorSq + (t21 * t21) / aMinorSq;
  theB = (t12 * t12) / aMajorSq + (t22 * t22) / aMinorSq;
  theC = (t11 * t12) / aMajorSq + (t21 * t22) / aMinorSq;
  theD = (t11 * t13) / aMajorSq + (t21 * t23) / aMinorSq;
  theE = (t12 * t13) / aMajorSq + (t22 * t23) / aMinorSq;
  theF = ((t13 * t13) / aMajorSq + (t23 * t23) / aMinorSq) - 1.0;
}

void gp_Elips2d::Mirror(const gp_Pnt2d& theP) { pos.Mirror(theP); }

gp_Elips2d gp_Elips2d::Mirrored(const gp_Pnt2d& theP) const
{
  gp_Elips2d aCopy = *this;
  aCopy.pos.Mirror(theP);
  return aCopy;
}

void gp_Elips2d::Mirror(const gp_Ax2d& theA) { pos.Mirror(theA); }

gp_Elips2d gp_Elips2d::Mirrored(const gp_Ax2d& theA) const
{
  gp_Elips2d aCopy = *this;
  aCopy.pos.Mirror(theA);
  return aCopy;
}

TKMATHLITE_NS_END
