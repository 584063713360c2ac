// TKMath-lite comparison suite: the cases NCollection_Mat3 and NCollection_Mat4 share.
//
// Not a header of its own: compare/NCollection_MatN_compare.cxx defines CMP_NC_MAT (the class template),
// CMP_NC_MAT_NAME (its name as a string literal), CMP_NC_MAT_VEC and CMP_NC_MAT_VEC_NAME (the vector template
// of its rows, and its name) and CMP_NC_MAT_N (3 or 4), then includes this file inside CMP_SIDE_BEGIN /
// CMP_SIDE_END.
#if !defined(CMP_NC_MAT) || !defined(CMP_NC_MAT_NAME) || !defined(CMP_NC_MAT_VEC) || !defined(CMP_NC_MAT_VEC_NAME) ||  \
    !defined(CMP_NC_MAT_N)
#error "define CMP_NC_MAT, CMP_NC_MAT_NAME, CMP_NC_MAT_VEC, CMP_NC_MAT_VEC_NAME and CMP_NC_MAT_N first"
#endif

#define CMP_NC_M CMP_NC_MAT<T>
#define CMP_NC_MV CMP_NC_MAT_VEC<T>

CMP_CASE_FD(CMP_NC_MAT, "Identity()", 20)
{
  (void)in;
  emit(out, CMP_NC_M::Identity());
}

CMP_CASE_FD(CMP_NC_MAT, "Zero()", 20)
{
  (void)in;
  emit(out, CMP_NC_M::Zero());
}

CMP_CASE_FD(CMP_NC_MAT, CMP_NC_MAT_NAME "()", 20)
{
  (void)in;
  emit(out, CMP_NC_M());
}

CMP_CASE_FD(CMP_NC_MAT, CMP_NC_MAT_NAME "(" CMP_NC_MAT_NAME "<OtherElement_t>)", kNCollectionCases)
{
  typedef typename std::conditional<std::is_same<T, float>::value, double, float>::type TheOther;
  const CMP_NC_MAT<TheOther> aSource = ncMake<CMP_NC_MAT<TheOther>>(in);
  emit(out, CMP_NC_M(aSource));
}

CMP_CASE_FD(CMP_NC_MAT, "ConvertFrom(" CMP_NC_MAT_NAME "<Other_t>)", kNCollectionCases)
{
  typedef typename std::conditional<std::is_same<T, float>::value, double, float>::type TheOther;
  const CMP_NC_MAT<TheOther> aSource = ncMake<CMP_NC_MAT<TheOther>>(in);
  CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  aMat.ConvertFrom(aSource);
  emit(out, aMat);
  aMat.ConvertFrom(CMP_NC_MAT<int>());
  emit(out, aMat);
}

CMP_CASE_FD(CMP_NC_MAT, "GetValue(size_t, size_t) const", kNCollectionCases)
{
  const CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  const size_t aRow = ncIndex(in, CMP_NC_MAT_N - 1);
  const size_t aCol = ncIndex(in, CMP_NC_MAT_N - 1);
  out.put(static_cast<double>(aMat.GetValue(aRow, aCol)));
}

CMP_CASE_FD(CMP_NC_MAT, "ChangeValue(size_t, size_t)", kNCollectionCases)
{
  CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  const size_t aRow = ncIndex(in, CMP_NC_MAT_N - 1);
  const size_t aCol = ncIndex(in, CMP_NC_MAT_N - 1);
  aMat.ChangeValue(aRow, aCol) = ncElem<T>(in);
  emit(out, aMat);
}

CMP_CASE_FD(CMP_NC_MAT, "SetValue(size_t, size_t, Element_t)", kNCollectionCases)
{
  CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  const size_t aRow = ncIndex(in, CMP_NC_MAT_N - 1);
  const size_t aCol = ncIndex(in, CMP_NC_MAT_N - 1);
  aMat.SetValue(aRow, aCol, ncElem<T>(in));
  emit(out, aMat);
}

CMP_CASE_FD(CMP_NC_MAT, "operator()(size_t, size_t)", kNCollectionCases)
{
  CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  const size_t aRow = ncIndex(in, CMP_NC_MAT_N - 1);
  const size_t aCol = ncIndex(in, CMP_NC_MAT_N - 1);
  aMat(aRow, aCol) = ncElem<T>(in);
  emit(out, aMat);
}

CMP_CASE_FD(CMP_NC_MAT, "operator()(size_t, size_t) const", kNCollectionCases)
{
  const CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  const size_t aRow = ncIndex(in, CMP_NC_MAT_N - 1);
  const size_t aCol = ncIndex(in, CMP_NC_MAT_N - 1);
  out.put(static_cast<double>(aMat(aRow, aCol)));
}

CMP_CASE_FD(CMP_NC_MAT, "GetRow(size_t) const", kNCollectionCases)
{
  const CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  emit(out, aMat.GetRow(ncIndex(in, CMP_NC_MAT_N - 1)));
}

CMP_CASE_FD(CMP_NC_MAT, "GetColumn(size_t) const", kNCollectionCases)
{
  const CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  emit(out, aMat.GetColumn(ncIndex(in, CMP_NC_MAT_N - 1)));
}

CMP_CASE_FD(CMP_NC_MAT, "GetDiagonal() const", kNCollectionCases)
{
  const CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  emit(out, aMat.GetDiagonal());
}

CMP_CASE_FD(CMP_NC_MAT, "InitZero()", kNCollectionCases)
{
  CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  aMat.InitZero();
  emit(out, aMat);
}

CMP_CASE_FD(CMP_NC_MAT, "IsZero() const", kNCollectionCases)
{
  CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  switch (in.pick(3))
  {
  case 0:
    aMat.InitZero();
    break;
  case 1:
    aMat.InitZero();
    aMat.ChangeData()[in.pick(CMP_NC_MAT_N * CMP_NC_MAT_N)] = in.flag() ? T(-0.0) : ncElem<T>(in);
    break;
  default:
    break;
  }
  out.put(aMat.IsZero());
}

CMP_CASE_FD(CMP_NC_MAT, "InitIdentity()", kNCollectionCases)
{
  CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  aMat.InitIdentity();
  emit(out, aMat);
}

CMP_CASE_FD(CMP_NC_MAT, "IsIdentity() const", kNCollectionCases)
{
  CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  switch (in.pick(3))
  {
  case 0:
    aMat.InitIdentity();
    break;
  case 1:
    aMat.InitIdentity();
    aMat.ChangeData()[in.pick(CMP_NC_MAT_N * CMP_NC_MAT_N)] = in.flag() ? T(-0.0) : ncElem<T>(in);
    break;
  default:
    break;
  }
  out.put(aMat.IsIdentity());
}

CMP_CASE_FD(CMP_NC_MAT, "IsEqual(" CMP_NC_MAT_NAME ") const", kNCollectionCases)
{
  const CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  const CMP_NC_M anOther = ncPartner(in, aMat);
  out.put(aMat.IsEqual(anOther));
}

CMP_CASE_FD(CMP_NC_MAT, "operator==(" CMP_NC_MAT_NAME ") const", kNCollectionCases)
{
  const CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  const CMP_NC_M anOther = ncPartner(in, aMat);
  out.put(aMat == anOther);
}

CMP_CASE_FD(CMP_NC_MAT, "operator!=(" CMP_NC_MAT_NAME ") const", kNCollectionCases)
{
  const CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  const CMP_NC_M anOther = ncPartner(in, aMat);
  out.put(aMat != anOther);
}

CMP_CASE_FD(CMP_NC_MAT, "GetData() const", kNCollectionCases)
{
  const CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  const T* aData = aMat.GetData();
  out.put(static_cast<const void*>(aData) == static_cast<const void*>(&aMat));
  out.put(static_cast<double>(aData[in.pick(CMP_NC_MAT_N * CMP_NC_MAT_N)]));
}

CMP_CASE_FD(CMP_NC_MAT, "ChangeData()", kNCollectionCases)
{
  CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  aMat.ChangeData()[in.pick(CMP_NC_MAT_N * CMP_NC_MAT_N)] = ncElem<T>(in);
  emit(out, aMat);
}

CMP_CASE_FD(CMP_NC_MAT, "operator*(" CMP_NC_MAT_VEC_NAME "<Element_t>) const", kNCollectionCases)
{
  const CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  const CMP_NC_MV aVec = ncMake<CMP_NC_MV>(in);
  emit(out, aMat * aVec);
}

//! The second factor of a product: a fresh draw mostly, the first factor itself, or a near copy.
#define CMP_NC_MAT_PAIR                                                                                                \
  const CMP_NC_M aFirst = ncMake<CMP_NC_M>(in);                                                                        \
  const CMP_NC_M aSecond = ncPartner(in, aFirst);

CMP_CASE_FD(CMP_NC_MAT, "Multiply(" CMP_NC_MAT_NAME ", " CMP_NC_MAT_NAME ")", kNCollectionCases)
{
  CMP_NC_MAT_PAIR
  emit(out, CMP_NC_M::Multiply(aFirst, aSecond));
}

CMP_CASE_FD(CMP_NC_MAT, "Multiply(" CMP_NC_MAT_NAME ")", kNCollectionCases)
{
  CMP_NC_MAT_PAIR
  CMP_NC_M aMat = aFirst;
  if (in.pick(5) == 0)
  {
    aMat.Multiply(aMat);
  }
  else
  {
    aMat.Multiply(aSecond);
  }
  emit(out, aMat);
}

CMP_CASE_FD(CMP_NC_MAT, "operator*=(" CMP_NC_MAT_NAME ")", kNCollectionCases)
{
  CMP_NC_MAT_PAIR
  CMP_NC_M aMat = aFirst;
  CMP_NC_M& aResult = (aMat *= aSecond);
  out.put(&aResult == &aMat);
  emit(out, aMat);
}

CMP_CASE_FD(CMP_NC_MAT, "operator*(" CMP_NC_MAT_NAME ") const", kNCollectionCases)
{
  CMP_NC_MAT_PAIR
  emit(out, aFirst * aSecond);
}

CMP_CASE_FD(CMP_NC_MAT, "Multiplied(" CMP_NC_MAT_NAME ") const", kNCollectionCases)
{
  CMP_NC_MAT_PAIR
  emit(out, aFirst.Multiplied(aSecond));
}

CMP_CASE_FD(CMP_NC_MAT, "Multiply(Element_t)", kNCollectionCases)
{
  CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  aMat.Multiply(ncScalar<T>(in));
  emit(out, aMat);
}

CMP_CASE_FD(CMP_NC_MAT, "operator*=(Element_t)", kNCollectionCases)
{
  CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  CMP_NC_M& aResult = (aMat *= ncScalar<T>(in));
  out.put(&aResult == &aMat);
  emit(out, aMat);
}

CMP_CASE_FD(CMP_NC_MAT, "operator*(Element_t) const", kNCollectionCases)
{
  const CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  emit(out, aMat * ncScalar<T>(in));
}

CMP_CASE_FD(CMP_NC_MAT, "Multiplied(Element_t) const", kNCollectionCases)
{
  const CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  emit(out, aMat.Multiplied(ncScalar<T>(in)));
}

CMP_CASE_FD(CMP_NC_MAT, "Divide(Element_t)", kNCollectionCases)
{
  CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  aMat.Divide(ncScalar<T>(in));
  emit(out, aMat);
}

CMP_CASE_FD(CMP_NC_MAT, "operator/=(Element_t)", kNCollectionCases)
{
  CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  CMP_NC_M& aResult = (aMat /= ncScalar<T>(in));
  out.put(&aResult == &aMat);
  emit(out, aMat);
}

CMP_CASE_FD(CMP_NC_MAT, "Divided(Element_t) const", kNCollectionCases)
{
  const CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  emit(out, aMat.Divided(ncScalar<T>(in)));
}

CMP_CASE_FD(CMP_NC_MAT, "operator/(Element_t) const", kNCollectionCases)
{
  const CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  emit(out, aMat / ncScalar<T>(in));
}

CMP_CASE_FD(CMP_NC_MAT, "Add(" CMP_NC_MAT_NAME ")", kNCollectionCases)
{
  CMP_NC_MAT_PAIR
  CMP_NC_M aMat = aFirst;
  aMat.Add(aSecond);
  emit(out, aMat);
}

CMP_CASE_FD(CMP_NC_MAT, "operator+=(" CMP_NC_MAT_NAME ")", kNCollectionCases)
{
  CMP_NC_MAT_PAIR
  CMP_NC_M aMat = aFirst;
  CMP_NC_M& aResult = (aMat += aSecond);
  out.put(&aResult == &aMat);
  emit(out, aMat);
}

CMP_CASE_FD(CMP_NC_MAT, "Subtract(" CMP_NC_MAT_NAME ")", kNCollectionCases)
{
  CMP_NC_MAT_PAIR
  CMP_NC_M aMat = aFirst;
  aMat.Subtract(in.flag() ? aMat : aSecond);
  emit(out, aMat);
}

CMP_CASE_FD(CMP_NC_MAT, "operator-=(" CMP_NC_MAT_NAME ")", kNCollectionCases)
{
  CMP_NC_MAT_PAIR
  CMP_NC_M aMat = aFirst;
  CMP_NC_M& aResult = (aMat -= aSecond);
  out.put(&aResult == &aMat);
  emit(out, aMat);
}

CMP_CASE_FD(CMP_NC_MAT, "Added(" CMP_NC_MAT_NAME ") const", kNCollectionCases)
{
  CMP_NC_MAT_PAIR
  emit(out, aFirst.Added(aSecond));
}

CMP_CASE_FD(CMP_NC_MAT, "operator+(" CMP_NC_MAT_NAME ") const", kNCollectionCases)
{
  CMP_NC_MAT_PAIR
  emit(out, aFirst + aSecond);
}

CMP_CASE_FD(CMP_NC_MAT, "Subtracted(" CMP_NC_MAT_NAME ") const", kNCollectionCases)
{
  CMP_NC_MAT_PAIR
  emit(out, aFirst.Subtracted(aSecond));
}

CMP_CASE_FD(CMP_NC_MAT, "operator-(" CMP_NC_MAT_NAME ") const", kNCollectionCases)
{
  CMP_NC_MAT_PAIR
  emit(out, aFirst - aSecond);
}

CMP_CASE_FD(CMP_NC_MAT, "Negated() const", kNCollectionCases)
{
  const CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  emit(out, aMat.Negated());
}

CMP_CASE_FD(CMP_NC_MAT, "operator-() const", kNCollectionCases)
{
  const CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  emit(out, -aMat);
}

CMP_CASE_FD(CMP_NC_MAT, "Transposed() const", kNCollectionCases)
{
  const CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  emit(out, aMat.Transposed());
}

CMP_CASE_FD(CMP_NC_MAT, "Transpose()", kNCollectionCases)
{
  CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  aMat.Transpose();
  emit(out, aMat);
}

CMP_CASE_FD(CMP_NC_MAT, "Adjoint() const", kNCollectionCases)
{
  const CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  emit(out, aMat.Adjoint());
}

CMP_CASE_FD(CMP_NC_MAT, "Inverted() const", kNCollectionCases)
{
  const CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  emit(out, aMat.Inverted());
}

CMP_CASE_FD(CMP_NC_MAT, "Map(Element_t*)", kNCollectionCases)
{
  T aData[CMP_NC_MAT_N * CMP_NC_MAT_N];
  for (int i = 0; i < CMP_NC_MAT_N * CMP_NC_MAT_N; ++i)
  {
    aData[i] = ncElem<T>(in);
  }
  const T* aConstData = aData;
  const CMP_NC_M& aSeen = CMP_NC_M::Map(aConstData);
  out.put(static_cast<const void*>(&aSeen) == static_cast<const void*>(aData));
  emit(out, aSeen);
  CMP_NC_M& aMapped = CMP_NC_M::Map(aData);
  aMapped.SetValue(ncIndex(in, CMP_NC_MAT_N - 1), ncIndex(in, CMP_NC_MAT_N - 1), ncElem<T>(in));
  for (int i = 0; i < CMP_NC_MAT_N * CMP_NC_MAT_N; ++i)
  {
    out.put(static_cast<double>(aData[i]));
  }
}

CMP_CASE_FD(CMP_NC_MAT, "DumpJson(Standard_OStream, Standard_Integer) const", kNCollectionCases)
{
  const CMP_NC_M aMat = ncMake<CMP_NC_M>(in);
  ncDumpJson(in, out, aMat);
}

#undef CMP_NC_MAT_PAIR
#undef CMP_NC_M
#undef CMP_NC_MV
