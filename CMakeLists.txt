cmake_minimum_required(VERSION 3.21)  # PROJECT_IS_TOP_LEVEL

project(tempo VERSION 0.1.0 LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Kept in variables because cmake/tempoConfig.cmake.in must ask consumers for the same versions.
set(TEMPO_EIGEN3_VERSION 3.4)
set(TEMPO_BOOST_VERSION 1.74)
set(TEMPO_NLOHMANN_JSON_VERSION 3)

find_package(Eigen3 ${TEMPO_EIGEN3_VERSION} REQUIRED NO_MODULE)
find_package(Boost ${TEMPO_BOOST_VERSION} REQUIRED)
find_package(nlohmann_json ${TEMPO_NLOHMANN_JSON_VERSION} REQUIRED)

add_library(tempo INTERFACE)
add_library(tempo::tempo ALIAS tempo)
target_compile_features(tempo INTERFACE cxx_std_20)
target_include_directories(tempo INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tempo INTERFACE Eigen3::Eigen Boost::headers nlohmann_json::nlohmann_json)

option(TEMPO_INSTALL "Generate tempo's install rules" ${PROJECT_IS_TOP_LEVEL})
if(TEMPO_INSTALL)
    set(tempo_config_dir ${CMAKE_INSTALL_DATADIR}/cmake/tempo)  # header-only: arch independent
    install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
    install(TARGETS tempo EXPORT tempoTargets)
    install(EXPORT tempoTargets NAMESPACE tempo:: DESTINATION ${tempo_config_dir})
    configure_package_config_file(cmake/tempoConfig.cmake.in
        ${CMAKE_CURRENT_BINARY_DIR}/tempoConfig.cmake
        INSTALL_DESTINATION ${tempo_config_dir})
    write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tempoConfigVersion.cmake
        COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
    install(FILES
        ${CMAKE_CURRENT_BINARY_DIR}/tempoConfig.cmake
        ${CMAKE_CURRENT_BINARY_DIR}/tempoConfigVersion.cmake
        DESTINATION ${tempo_config_dir})
endif()

# Everything below is for developing tempo itself; a project that adds tempo with
# add_subdirectory gets neither these options nor their targets.
if(NOT PROJECT_IS_TOP_LEVEL)
    return()
endif()

# tempo promises standard C++20, so its own programs are built without GNU extensions.
set(CMAKE_CXX_EXTENSIONS OFF)

# A plain `cmake -B dir` would otherwise build tests and benchmarks without optimisation.
get_property(tempo_multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
if(NOT tempo_multi_config AND NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TEMPO_BUILD_TESTS "Build tempo's tests" ON)
option(TEMPO_BUILD_EXAMPLES "Build tempo's examples" ON)
option(TEMPO_BUILD_CLI "Build (and install) the tempo command line; needs CLI11" ON)
option(TEMPO_BUILD_BENCHMARKS "Build tempo's benchmarks" ON)
option(TEMPO_BUILD_FUZZERS "Build the libFuzzer targets of fuzz/ (clang only; see scripts/fuzz)" OFF)
option(TEMPO_SINGLE_HEADER "Compile the unit tests against single_include/ instead of include/" OFF)
option(TEMPO_UNIT_TESTS_ONLY
    "Of the tests, build only the unit and static_assert tests (no header, freshness or consumer checks)" OFF)
# Randomized property tests draw this many times fewer random instances (never fewer properties,
# never a weaker oracle): the sanitizer build runs each instance many times slower.
set(TEMPO_TEST_REPETITION_DIVISOR 1 CACHE STRING
    "Divide the repetition counts of the randomized unit tests by this (1: full counts)")
if(NOT TEMPO_TEST_REPETITION_DIVISOR MATCHES "^[1-9][0-9]*$")
    message(FATAL_ERROR "TEMPO_TEST_REPETITION_DIVISOR must be a positive integer, not '${TEMPO_TEST_REPETITION_DIVISOR}'")
endif()

# Warnings are errors for tempo's own programs only; consumers choose their own flags.
add_library(tempo_warnings INTERFACE)
target_compile_options(tempo_warnings INTERFACE
    $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall -Wextra -Wpedantic -Werror>)

# DESIGN.md §6: the KIT Bimanual Actions data sits beside the project root when present; the
# tests, the benchmarks and the examples' default paths read it from there.
cmake_path(SET tempo_bimacs_default NORMALIZE ${PROJECT_SOURCE_DIR}/../shared/data/bimacs)
set(TEMPO_BIMACS_DIR ${tempo_bimacs_default} CACHE PATH "KIT Bimanual Actions data")
add_library(tempo_bimacs_data INTERFACE)
target_compile_definitions(tempo_bimacs_data INTERFACE TEMPO_BIMACS_DIR="${TEMPO_BIMACS_DIR}")

# Tests before the command line and the examples: Ninja starts ready jobs in the order the
# targets are defined, and the unit tests' few large translation units are what a build waits for.
if(TEMPO_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
# The command line is tempo's main program, not an example: it has its own option, install
# rule and tests (examples/tempo/tests, registered with the other tests).
if(TEMPO_BUILD_CLI)
    # Build trees kept from when the program was examples/tempo.cpp hold it where its folder's
    # build tree now goes, and would not configure.
    set(tempo_old_cli ${PROJECT_BINARY_DIR}/examples/tempo)
    if(EXISTS ${tempo_old_cli} AND NOT IS_DIRECTORY ${tempo_old_cli})
        file(REMOVE ${tempo_old_cli})
    endif()
    add_subdirectory(examples/tempo)
endif()
if(TEMPO_BUILD_EXAMPLES)
    add_subdirectory(examples)
endif()
if(TEMPO_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
endif()
if(TEMPO_BUILD_FUZZERS)
    add_subdirectory(fuzz)
endif()
