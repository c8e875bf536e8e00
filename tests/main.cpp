// The one translation unit that holds doctest's runner; the unit-*.cpp files hold only tests.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
