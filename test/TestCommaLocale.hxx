// TKMath-lite unit tests: a locale with ',' as decimal separator, for the tests of what must ignore the locale.
#ifndef TKMathLite_TestCommaLocale_hxx
#define TKMathLite_TestCommaLocale_hxx

#include <clocale>
#include <cstdlib>
#include <string>

#include <locale.h>

// The build gives the name and the directory to put in LOCPATH (cmake/CommaLocale.cmake); empty: none found.
#if !defined(TKML_COMMA_LOCALE_NAME)
#define TKML_COMMA_LOCALE_NAME ""
#define TKML_COMMA_LOCALE_DIR ""
#endif

namespace tkml_test
{
//! Runs f with LOCPATH pointing at the build's locales (when the build compiled one), then restores LOCPATH.
template <typename TheFunction> auto withLocalePath(TheFunction theFunction) -> decltype(theFunction())
{
  const char* aLocPath = std::getenv("LOCPATH");
  const bool hadLocPath = aLocPath != nullptr;
  const std::string aSaved = hadLocPath ? aLocPath : "";
  if (TKML_COMMA_LOCALE_DIR[0] != '\0')
  {
    setenv("LOCPATH", TKML_COMMA_LOCALE_DIR, 1);
  }
  auto aResult = theFunction();
  if (hadLocPath)
  {
    setenv("LOCPATH", aSaved.c_str(), 1);
  }
  else
  {
    unsetenv("LOCPATH");
  }
  return aResult;
}

//! The process locale set to the comma locale (LC_ALL) while the object lives, then put back. active() is false
//! when the machine has no such locale.
class ProcessCommaLocale
{
public:
  ProcessCommaLocale()
  {
    const char* aCurrent = std::setlocale(LC_ALL, nullptr);
    mySaved = aCurrent != nullptr ? aCurrent : "C";
    myIsActive = TKML_COMMA_LOCALE_NAME[0] != '\0' &&
                 withLocalePath([] { return std::setlocale(LC_ALL, TKML_COMMA_LOCALE_NAME) != nullptr; });
  }
  ~ProcessCommaLocale() { std::setlocale(LC_ALL, mySaved.c_str()); }
  ProcessCommaLocale(const ProcessCommaLocale&) = delete;
  ProcessCommaLocale& operator=(const ProcessCommaLocale&) = delete;
  bool active() const { return myIsActive; }

private:
  std::string mySaved;
  bool myIsActive;
};

//! The comma locale for this thread only (uselocale) while the object lives.
class ThreadCommaLocale
{
public:
  ThreadCommaLocale() : myLocale(static_cast<locale_t>(0)), myPrevious(static_cast<locale_t>(0))
  {
    if (TKML_COMMA_LOCALE_NAME[0] != '\0')
    {
      myLocale =
          withLocalePath([] { return newlocale(LC_ALL_MASK, TKML_COMMA_LOCALE_NAME, static_cast<locale_t>(0)); });
    }
    if (myLocale != static_cast<locale_t>(0))
    {
      myPrevious = uselocale(myLocale);
    }
  }
  ~ThreadCommaLocale()
  {
    if (myLocale != static_cast<locale_t>(0))
    {
      uselocale(myPrevious);
      freelocale(myLocale);
    }
  }
  ThreadCommaLocale(const ThreadCommaLocale&) = delete;
  ThreadCommaLocale& operator=(const ThreadCommaLocale&) = delete;
  bool active() const { return myLocale != static_cast<locale_t>(0); }
  locale_t handle() const { return myLocale; }

private:
  locale_t myLocale;
  locale_t myPrevious;
};

//! The reason printed when a test cannot run without the comma locale.
inline const char* noCommaLocale()
{
  return "no locale with ',' as decimal separator: install the `locales` package (its sources are enough: the "
         "build compiles de_DE.UTF-8 with localedef) and configure again";
}
} // namespace tkml_test

#endif
