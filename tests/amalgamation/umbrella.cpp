// Preprocessed, not compiled: what a program that includes tempo sees (tests/CMakeLists.txt).
#include <tempo/tempo.hpp>
