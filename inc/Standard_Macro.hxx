// TKMath-lite: compiler and export macros of the Standard layer.
#ifndef TKMathLite_Standard_Macro_hxx
#define TKMathLite_Standard_Macro_hxx

//! The shipped library keeps every name global, as OCCT does. The comparison suite compiles the
//! same sources a second time with TKMATHLITE_NAMESPACE set, so that its copy of the clone lives in
//! a namespace of its own and no symbol collides with the real OCCT linked into the same process.
#if defined(TKMATHLITE_NAMESPACE)
#define TKMATHLITE_NS_BEGIN                                                                                            \
  namespace TKMATHLITE_NAMESPACE                                                                                       \
  {
#define TKMATHLITE_NS_END }
#else
#define TKMATHLITE_NS_BEGIN
#define TKMATHLITE_NS_END
#endif

// A static library needs no export decoration; the macros stay so that user code naming them compiles.
#define Standard_EXPORT
#define Standard_EXPORTEXTERN extern
#define Standard_EXPORTEXTERNC extern "C"
#define Standard_IMPORT extern
#define Standard_IMPORTC extern "C"

#define Standard_OVERRIDE override
#define Standard_DELETE = delete
#define Standard_NOEXCEPT noexcept
#define Standard_HIDDEN

#if defined(__has_cpp_attribute)
#if __has_cpp_attribute(fallthrough) && __cplusplus >= 201703L
#define Standard_FALLTHROUGH [[fallthrough]];
#endif
#endif
#if !defined(Standard_FALLTHROUGH)
#if defined(__GNUC__) && __GNUC__ >= 7
#define Standard_FALLTHROUGH __attribute__((fallthrough));
#else
#define Standard_FALLTHROUGH
#endif
#endif

#if __cplusplus >= 201703L
#define Standard_NODISCARD [[nodiscard]]
#elif defined(__GNUC__)
#define Standard_NODISCARD __attribute__((warn_unused_result))
#else
#define Standard_NODISCARD
#endif

#if defined(__GNUC__)
#define Standard_UNUSED __attribute__((unused))
#define Standard_NOINLINE __attribute__((noinline))
//! For the library's own small helpers on hot paths, which must inline even where the compiler's
//! growth budget (link-time optimisation of a large binary) would refuse.
#define TKMATHLITE_ALWAYS_INLINE inline __attribute__((always_inline))
//! For the library's own members whose body is a few header-inline calls: inline all of them into it,
//! whatever budget a link-time-optimised program has left.
#define TKMATHLITE_FLATTEN __attribute__((flatten))
//! For the header-inline members that can throw (a _Raise_if check in their body or in a header-inline
//! member they call). A user's No_Exception / No_<Class> define removes those checks from the user's copy
//! of each such member, while the library's compiled members must keep them, as OCCT's do. Both copies
//! carry the same symbol, and a link (with -flto above all) keeps one body for both, so inside the
//! library they are forced inline when each source file is compiled: the library's members then hold
//! their own checked copies, and no call of theirs is left for the user's copy to answer.
#ifdef TKMATHLITE_BUILDING_LIBRARY
#define TKMATHLITE_CHECKED_INLINE inline __attribute__((always_inline))
#else
#define TKMATHLITE_CHECKED_INLINE inline
#endif
#define Standard_DEPRECATED(theMsg) __attribute__((deprecated(theMsg)))
#define Standard_DISABLE_DEPRECATION_WARNINGS _Pragma("GCC diagnostic ignored \"-Wdeprecated-declarations\"")
#define Standard_ENABLE_DEPRECATION_WARNINGS _Pragma("GCC diagnostic warning \"-Wdeprecated-declarations\"")
#else
#define Standard_UNUSED
#define Standard_NOINLINE
#define TKMATHLITE_ALWAYS_INLINE inline
#define TKMATHLITE_FLATTEN
#define TKMATHLITE_CHECKED_INLINE inline
#define Standard_DEPRECATED(theMsg)
#define Standard_DISABLE_DEPRECATION_WARNINGS
#define Standard_ENABLE_DEPRECATION_WARNINGS
#endif

#define Standard_THREADLOCAL thread_local
#define Standard_HASATOMIC
#define Standard_ATOMIC(theType) std::atomic<theType>

#endif
