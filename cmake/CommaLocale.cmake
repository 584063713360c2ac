# A locale whose decimal separator is ',' (de_DE.UTF-8), for the tests that check that Printf, Sprintf, Strtod, ...
# print and read numbers in the C locale whatever the process locale. The system's when it has it; else compiled
# once into the build tree with localedef from the locale sources of Debian's `locales` package (no root needed,
# a few seconds). tkmathlite_use_comma_locale(<source>...) gives those sources TKML_COMMA_LOCALE_NAME (empty when
# no such locale can be had: the tests then say so and check the C locale only) and TKML_COMMA_LOCALE_DIR (the
# LOCPATH to set first, empty for the system's locales). The search runs once, at the first call.

function(tkmathlite_find_comma_locale)
  set(aName "")
  set(aDir "")
  execute_process(COMMAND locale -a OUTPUT_VARIABLE aLocales ERROR_QUIET RESULT_VARIABLE aStatus)
  if(aStatus EQUAL 0 AND aLocales MATCHES "(^|\n)de_DE\\.(utf8|UTF-8)(\n|$)")
    set(aName "de_DE.UTF-8")
    message(STATUS "Comma-decimal locale for the tests: the system's de_DE.UTF-8")
  else()
    find_program(TKML_LOCALEDEF localedef)
    set(aRoot ${PROJECT_BINARY_DIR}/locales)
    if(TKML_LOCALEDEF AND EXISTS /usr/share/i18n/locales/de_DE)
      if(NOT EXISTS ${aRoot}/de_DE.UTF-8/LC_NUMERIC)
        file(MAKE_DIRECTORY ${aRoot})
        execute_process(COMMAND ${TKML_LOCALEDEF} -i de_DE -f UTF-8 ${aRoot}/de_DE.UTF-8 OUTPUT_QUIET ERROR_QUIET)
      endif()
      if(EXISTS ${aRoot}/de_DE.UTF-8/LC_NUMERIC)
        set(aName "de_DE.UTF-8")
        set(aDir ${aRoot})
        message(STATUS "Comma-decimal locale for the tests: de_DE.UTF-8 compiled into ${aRoot}")
      endif()
    endif()
    if(aName STREQUAL "")
      message(STATUS "No de_DE.UTF-8 locale (nor localedef and the `locales` sources): the C-locale printing "
                     "tests check the C locale only")
    endif()
  endif()
  set_property(GLOBAL PROPERTY TKML_COMMA_LOCALE_NAME "${aName}")
  set_property(GLOBAL PROPERTY TKML_COMMA_LOCALE_DIR "${aDir}")
  set_property(GLOBAL PROPERTY TKML_COMMA_LOCALE_SEARCHED ON)
endfunction()

function(tkmathlite_use_comma_locale)
  get_property(aSearched GLOBAL PROPERTY TKML_COMMA_LOCALE_SEARCHED)
  if(NOT aSearched)
    tkmathlite_find_comma_locale()
  endif()
  get_property(aName GLOBAL PROPERTY TKML_COMMA_LOCALE_NAME)
  get_property(aDir GLOBAL PROPERTY TKML_COMMA_LOCALE_DIR)
  set_property(SOURCE ${ARGN} APPEND PROPERTY COMPILE_DEFINITIONS TKML_COMMA_LOCALE_NAME="${aName}"
                                                                   TKML_COMMA_LOCALE_DIR="${aDir}")
endfunction()
