// TKMath-lite comparison suite: the cases NCollection_Vec2, NCollection_Vec3 and NCollection_Vec4 share.
//
// Not a header of its own: compare/NCollection_VecN_compare.cxx defines CMP_NC_VEC (the class template) and
// CMP_NC_VEC_NAME (its name as a string literal) and includes this file inside CMP_SIDE_BEGIN / CMP_SIDE_END,
// once, for float and double components (CMP_CASE_FD).
#if !defined(CMP_NC_VEC) || !defined(CMP_NC_VEC_NAME)
#error "define CMP_NC_VEC and CMP_NC_VEC_NAME before including Compare_NCollectionVecCases.hxx"
#endif

//! A vector of the class under test, and the number of its components.
#define CMP_NC_V CMP_NC_VEC<T>

CMP_CASE_FD(CMP_NC_VEC, "Length()", 20)
{
  (void)in;
  out.put(CMP_NC_V::Length());
}

CMP_CASE_FD(CMP_NC_VEC, CMP_NC_VEC_NAME "()", 20)
{
  (void)in;
  emit(out, CMP_NC_V());
}

CMP_CASE_FD(CMP_NC_VEC, CMP_NC_VEC_NAME "(Element_t)", kNCollectionCases) { emit(out, CMP_NC_V(ncElem<T>(in))); }

// Conversion from the other element type (float <-> double, rounding and overflowing) and from int.
CMP_CASE_FD(CMP_NC_VEC, CMP_NC_VEC_NAME "(" CMP_NC_VEC_NAME "<OtherElement_t>)", kNCollectionCases)
{
  typedef typename std::conditional<std::is_same<T, float>::value, double, float>::type TheOther;
  const CMP_NC_VEC<TheOther> aSource = ncMake<CMP_NC_VEC<TheOther>>(in);
  emit(out, CMP_NC_V(aSource));
  CMP_NC_VEC<int> anInts(in.pick(200) - 100);
  anInts.x() = in.pick(2001) - 1000;
  emit(out, CMP_NC_V(anInts));
}

CMP_CASE_FD(CMP_NC_VEC, "x() const", kNCollectionCases)
{
  const CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  out.put(static_cast<double>(aV.x()));
}

CMP_CASE_FD(CMP_NC_VEC, "y() const", kNCollectionCases)
{
  const CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  out.put(static_cast<double>(aV.y()));
}

CMP_CASE_FD(CMP_NC_VEC, "xy() const", kNCollectionCases)
{
  const CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  emit(out, aV.xy());
}

CMP_CASE_FD(CMP_NC_VEC, "yx() const", kNCollectionCases)
{
  const CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  emit(out, aV.yx());
}

CMP_CASE_FD(CMP_NC_VEC, "x()", kNCollectionCases)
{
  CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  aV.x() = ncElem<T>(in);
  aV.x() += T(1);
  emit(out, aV);
}

CMP_CASE_FD(CMP_NC_VEC, "y()", kNCollectionCases)
{
  CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  aV.y() = ncElem<T>(in);
  aV.y() *= T(2);
  emit(out, aV);
}

CMP_CASE_FD(CMP_NC_VEC, "IsEqual(" CMP_NC_VEC_NAME ") const", kNCollectionCases)
{
  const CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  const CMP_NC_V aW = ncPartner(in, aV);
  out.put(aV.IsEqual(aW));
  out.put(aW.IsEqual(aV));
}

CMP_CASE_FD(CMP_NC_VEC, "operator==(" CMP_NC_VEC_NAME ") const", kNCollectionCases)
{
  const CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  const CMP_NC_V aW = ncPartner(in, aV);
  out.put(aV == aW);
}

CMP_CASE_FD(CMP_NC_VEC, "operator!=(" CMP_NC_VEC_NAME ") const", kNCollectionCases)
{
  const CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  const CMP_NC_V aW = ncPartner(in, aV);
  out.put(aV != aW);
}

CMP_CASE_FD(CMP_NC_VEC, "GetData() const", kNCollectionCases)
{
  const CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  const T* aData = aV.GetData();
  out.put(static_cast<const void*>(aData) == static_cast<const void*>(&aV));
  for (int i = 0; i < CMP_NC_V::Length(); ++i)
  {
    out.put(static_cast<double>(aData[i]));
  }
}

CMP_CASE_FD(CMP_NC_VEC, "ChangeData()", kNCollectionCases)
{
  CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  T* aData = aV.ChangeData();
  aData[in.pick(CMP_NC_V::Length())] = ncElem<T>(in);
  emit(out, aV);
}

CMP_CASE_FD(CMP_NC_VEC, "operator const Element_t*() const", kNCollectionCases)
{
  const CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  const T* aData = aV;
  out.put(static_cast<const void*>(aData) == static_cast<const void*>(aV.GetData()));
  out.put(static_cast<double>(aV[1]));
  out.put(static_cast<double>(aData[0]));
}

CMP_CASE_FD(CMP_NC_VEC, "operator Element_t*()", kNCollectionCases)
{
  CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  T* aData = aV;
  aData[0] = ncElem<T>(in);
  aV[1] = ncElem<T>(in);
  emit(out, aV);
}

//! a op= b for the compound assignments; b is sometimes a itself.
#define CMP_NC_VEC_COMPOUND(theOp, theMember)                                                                          \
  CMP_CASE_FD(CMP_NC_VEC, theMember "(" CMP_NC_VEC_NAME ")", kNCollectionCases)                                        \
  {                                                                                                                    \
    CMP_NC_V aV = ncMake<CMP_NC_V>(in);                                                                                \
    if (in.pick(6) == 0)                                                                                               \
    {                                                                                                                  \
      CMP_NC_V& aResult = (aV theOp aV);                                                                               \
      out.put(&aResult == &aV);                                                                                        \
    }                                                                                                                  \
    else                                                                                                               \
    {                                                                                                                  \
      const CMP_NC_V aW = ncPartner(in, aV);                                                                           \
      CMP_NC_V& aResult = (aV theOp aW);                                                                               \
      out.put(&aResult == &aV);                                                                                        \
    }                                                                                                                  \
    emit(out, aV);                                                                                                     \
  }

CMP_NC_VEC_COMPOUND(+=, "operator+=")
CMP_NC_VEC_COMPOUND(-=, "operator-=")
CMP_NC_VEC_COMPOUND(*=, "operator*=")
CMP_NC_VEC_COMPOUND(/=, "operator/=")

//! The hidden friend a op b.
#define CMP_NC_VEC_FRIEND(theOp, theMember)                                                                            \
  CMP_CASE_FD(CMP_NC_VEC, theMember "(" CMP_NC_VEC_NAME ", " CMP_NC_VEC_NAME ")", kNCollectionCases)                   \
  {                                                                                                                    \
    const CMP_NC_V aV = ncMake<CMP_NC_V>(in);                                                                          \
    const CMP_NC_V aW = ncPartner(in, aV);                                                                             \
    emit(out, aV theOp aW);                                                                                            \
  }

CMP_NC_VEC_FRIEND(+, "operator+")
CMP_NC_VEC_FRIEND(-, "operator-")
CMP_NC_VEC_FRIEND(*, "operator*")
CMP_NC_VEC_FRIEND(/, "operator/")

CMP_CASE_FD(CMP_NC_VEC, "operator-() const", kNCollectionCases)
{
  const CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  emit(out, -aV);
}

CMP_CASE_FD(CMP_NC_VEC, "Multiply(Element_t)", kNCollectionCases)
{
  CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  aV.Multiply(ncScalar<T>(in));
  emit(out, aV);
}

CMP_CASE_FD(CMP_NC_VEC, "Multiplied(Element_t) const", kNCollectionCases)
{
  const CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  emit(out, aV.Multiplied(ncScalar<T>(in)));
}

CMP_CASE_FD(CMP_NC_VEC, "operator*=(Element_t)", kNCollectionCases)
{
  CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  CMP_NC_V& aResult = (aV *= ncScalar<T>(in));
  out.put(&aResult == &aV);
  emit(out, aV);
}

CMP_CASE_FD(CMP_NC_VEC, "operator/=(Element_t)", kNCollectionCases)
{
  CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  CMP_NC_V& aResult = (aV /= ncScalar<T>(in));
  out.put(&aResult == &aV);
  emit(out, aV);
}

CMP_CASE_FD(CMP_NC_VEC, "operator*(Element_t) const", kNCollectionCases)
{
  const CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  emit(out, aV * ncScalar<T>(in));
}

CMP_CASE_FD(CMP_NC_VEC, "cwiseMin(" CMP_NC_VEC_NAME ") const", kNCollectionCases)
{
  const CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  const CMP_NC_V aW = ncPartner(in, aV);
  emit(out, aV.cwiseMin(aW));
}

CMP_CASE_FD(CMP_NC_VEC, "cwiseMax(" CMP_NC_VEC_NAME ") const", kNCollectionCases)
{
  const CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  const CMP_NC_V aW = ncPartner(in, aV);
  emit(out, aV.cwiseMax(aW));
}

CMP_CASE_FD(CMP_NC_VEC, "cwiseAbs() const", kNCollectionCases)
{
  const CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  emit(out, aV.cwiseAbs());
  // the integer instantiation takes the absolute value through int
  CMP_NC_VEC<int> anInts(in.pick(2001) - 1000);
  anInts.y() = in.pick(2001) - 1000;
  const CMP_NC_VEC<int> anAbs = anInts.cwiseAbs();
  out.put(anAbs.x());
  out.put(anAbs.y());
}

CMP_CASE_FD(CMP_NC_VEC, "maxComp() const", kNCollectionCases)
{
  CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  if (in.pick(4) == 0)
  {
    aV.x() = aV.y(); // ties
  }
  out.put(static_cast<double>(aV.maxComp()));
}

CMP_CASE_FD(CMP_NC_VEC, "minComp() const", kNCollectionCases)
{
  CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  if (in.pick(4) == 0)
  {
    aV.x() = aV.y();
  }
  out.put(static_cast<double>(aV.minComp()));
}

CMP_CASE_FD(CMP_NC_VEC, "Dot(" CMP_NC_VEC_NAME ") const", kNCollectionCases)
{
  const CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  const CMP_NC_V aW = ncPartner(in, aV);
  out.put(static_cast<double>(aV.Dot(aW)));
}

CMP_CASE_FD(CMP_NC_VEC, "DumpJson(Standard_OStream, Standard_Integer) const", kNCollectionCases)
{
  const CMP_NC_V aV = ncMake<CMP_NC_V>(in);
  ncDumpJson(in, out, aV);
  std::stringstream aDefault;
  aV.DumpJson(aDefault);
  out.text(aDefault.str());
}

#undef CMP_NC_VEC_COMPOUND
#undef CMP_NC_VEC_FRIEND
#undef CMP_NC_V
