// TKMath-lite internal: keeping the coordinates a member reads and writes forwardable from store to load.
//
// A load that spans more than one earlier store still in the store buffer, or only part of one, cannot
// take its value from them: it waits until they have been written to the cache (some ten to twenty
// cycles). Callers compiled with SLP vectorisation read and write coordinates in 16-byte pairs, others one
// by one. A member that reads its inputs one by one and writes its results in pairs forwards with both:
// an 8-byte load takes either half of a 16-byte store, and a 16-byte load takes a whole one. The values
// are the same doubles either way; only the widths of the loads and stores change.
#ifndef TKMathLite_TKMathLite_Forwarding_hxx
#define TKMathLite_TKMathLite_Forwarding_hxx

#include "Standard_TypeDef.hxx"
#include "gp_Mat.hxx"
#include "gp_XYZ.hxx"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

//! On a member: GCC's SLP vectoriser off, so that the member reads coordinates one by one (it would load
//! pairs, or a pair straddling two coordinates a caller has just written, and copy through the stack).
#if defined(__GNUC__) && !defined(__clang__)
#define TKMATHLITE_SCALAR_LOADS __attribute__((optimize("no-tree-slp-vectorize")))
#else
#define TKMATHLITE_SCALAR_LOADS
#endif

TKMATHLITE_NS_BEGIN

namespace TKMathLite_Forwarding
{
//! theValue, read as an 8-byte load of its own: the empty asm hides where the value came from, so no
//! vectoriser (GCC's or clang's) merges it with a neighbour into a 16-byte load.
inline Standard_Real Load(const Standard_Real& theValue)
{
  Standard_Real aValue = theValue;
#if defined(__GNUC__) && defined(__SSE2__)
  __asm__("" : "+x"(aValue));
#endif
  return aValue;
}

//! A copy of theXYZ read one coordinate at a time (Load).
inline gp_XYZ LoadXYZ(const gp_XYZ& theXYZ) { return gp_XYZ(Load(theXYZ.X()), Load(theXYZ.Y()), Load(theXYZ.Z())); }

//! theTarget[0] = theFirst, theTarget[1] = theSecond, as one 16-byte store where the target has one.
inline void StorePair(Standard_Real* theTarget, const Standard_Real theFirst, const Standard_Real theSecond)
{
#if defined(__SSE2__)
  _mm_storeu_pd(theTarget, _mm_set_pd(theSecond, theFirst));
#else
  theTarget[0] = theFirst;
  theTarget[1] = theSecond;
#endif
}

//! Writes the nine entries into theMat, row by row, as four pairs and the last entry alone (gp_Mat keeps
//! its entries as one row-major block of nine doubles, so a pair may span two rows).
inline void StoreMatrix(gp_Mat& theMat, const Standard_Real (&theEntries)[3][3])
{
  Standard_Real* aTarget = &theMat.ChangeValue(1, 1);
  StorePair(aTarget, theEntries[0][0], theEntries[0][1]);
  StorePair(aTarget + 2, theEntries[0][2], theEntries[1][0]);
  StorePair(aTarget + 4, theEntries[1][1], theEntries[1][2]);
  StorePair(aTarget + 6, theEntries[2][0], theEntries[2][1]);
  aTarget[8] = theEntries[2][2];
}
} // namespace TKMathLite_Forwarding

TKMATHLITE_NS_END

#endif
