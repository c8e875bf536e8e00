find_package(doctest REQUIRED)
include(doctest)  # doctestConfig.cmake puts its module directory on CMAKE_MODULE_PATH

file(GLOB_RECURSE tempo_headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
    ${PROJECT_SOURCE_DIR}/include/tempo/*.hpp)

if(TEMPO_SINGLE_HEADER)
    # Forwarding headers let a test include "tempo/<area>/x.hpp" and still get the amalgamation.
    set(forward_dir ${CMAKE_CURRENT_BINARY_DIR}/single-forward)
    foreach(header IN LISTS tempo_headers)
        if(NOT header STREQUAL "tempo/tempo.hpp")
            file(CONFIGURE OUTPUT ${forward_dir}/${header} CONTENT "#include <tempo/tempo.hpp>\n")
        endif()
    endforeach()
    add_library(tempo_single INTERFACE)
    target_compile_features(tempo_single INTERFACE cxx_std_20)
    target_include_directories(tempo_single INTERFACE ${PROJECT_SOURCE_DIR}/single_include ${forward_dir})
    target_link_libraries(tempo_single INTERFACE Eigen3::Eigen Boost::headers nlohmann_json::nlohmann_json)
    set(tempo_under_test tempo_single)
else()
    set(tempo_under_test tempo::tempo)
endif()

file(GLOB tempo_unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit-*.cpp)
add_executable(tempo_unit_tests main.cpp ${tempo_unit_sources})
target_include_directories(tempo_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tempo_unit_tests PRIVATE ${tempo_under_test} doctest::doctest tempo_warnings tempo_bimacs_data)
target_compile_definitions(tempo_unit_tests PRIVATE
    TEMPO_TEST_REPETITION_DIVISOR=${TEMPO_TEST_REPETITION_DIVISOR})
doctest_discover_tests(tempo_unit_tests TEST_PREFIX "unit/")

# Compiling the unit tests is most of the time a check takes: every file parses Eigen, Boost and
# nlohmann and instantiates (and optimises) the same GMM, QP and search code. A unity build
# compiles the files of areas that share that code as one translation unit each. Learning and
# planning share the most (the learning stage, the pipeline), so they are one group; the others
# share little, and one group bigger than a quarter of the work would make the two stages'
# four jobs on two cores wait for it. Each unit file keeps its helpers in a namespace of its
# own, so that the files cannot see each other's. Off for the edit loop when one file is
# changed again and again.
option(TEMPO_UNITY_TESTS "Compile the unit tests as a few unity translation units" ON)
if(TEMPO_UNITY_TESTS)
    set(tempo_unity_groups
        "learning: unit-learning unit-task-model unit-subtasks unit-synth unit-pipeline unit-evaluation"
        "numerics: unit-qp unit-stats unit-most-likely unit-plan"
        "io: unit-io unit-plan-json unit-svg"
        "algebra: unit-allen unit-search unit-timing")
    set(tempo_grouped_sources)
    foreach(group IN LISTS tempo_unity_groups)
        string(REPLACE ":" "" group "${group}")
        separate_arguments(group UNIX_COMMAND "${group}")
        list(POP_FRONT group name)
        foreach(stem IN LISTS group)
            set(source ${CMAKE_CURRENT_SOURCE_DIR}/${stem}.cpp)
            set_source_files_properties(${source} PROPERTIES UNITY_GROUP ${name})
            list(APPEND tempo_grouped_sources ${source})
        endforeach()
    endforeach()
    # A new unit file must join a group, or it would silently be compiled on its own.
    foreach(source IN LISTS tempo_unit_sources)
        if(NOT source IN_LIST tempo_grouped_sources)
            message(FATAL_ERROR "${source} belongs to no unity group in tests/CMakeLists.txt")
        endif()
    endforeach()
    set_source_files_properties(main.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
    set_target_properties(tempo_unit_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
endif()

# What every unit file parses first (doctest, Eigen, the whole library behind the umbrella),
# parsed once per build instead of once per unity group. main.cpp configures doctest before
# including it, so it keeps its own parse.
option(TEMPO_PRECOMPILED_TEST_HEADERS "Precompile the headers every unit test includes" ON)
if(TEMPO_PRECOMPILED_TEST_HEADERS)
    target_precompile_headers(tempo_unit_tests PRIVATE <doctest/doctest.h> <Eigen/Core> <tempo/tempo.hpp>)
    set_source_files_properties(main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
endif()

if(TEMPO_UNIT_TESTS_ONLY)
    return()
endif()

# Compiling is the test: a failed static_assert breaks the default build.
file(GLOB tempo_static_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/static/*.cpp)
if(tempo_static_sources)
    add_library(tempo_static_tests OBJECT ${tempo_static_sources})
    target_link_libraries(tempo_static_tests PRIVATE ${tempo_under_test} tempo_warnings)
endif()

# Each header, included twice on its own, must compile warning-free: it includes what it uses
# and is guarded against double inclusion.
foreach(header IN LISTS tempo_headers)
    set(source ${CMAKE_CURRENT_BINARY_DIR}/header-check/${header}.cpp)
    file(CONFIGURE OUTPUT ${source} CONTENT "#include \"${header}\"\n#include \"${header}\"\n")
    list(APPEND tempo_header_check_sources ${source})
endforeach()
add_library(tempo_header_check OBJECT ${tempo_header_check_sources})
target_link_libraries(tempo_header_check PRIVATE tempo::tempo tempo_warnings)
# What is checked is the front end's verdict; nothing is emitted, so nothing is worth optimising.
target_compile_options(tempo_header_check PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-O0>)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME single_header_fresh
    COMMAND ${Python3_EXECUTABLE} tools/amalgamate --check
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The amalgamation is the same program as include/: a translation unit that includes the
# umbrella is preprocessed against each edition (the "objects" are preprocessed text) and the
# two texts must agree line for line (blank lines aside). With the freshness check above this
# stands in for compiling the whole unit suite against single_include/, which the single-header
# preset still does by hand.
foreach(edition IN ITEMS include single)
    add_library(tempo_preprocessed_${edition} OBJECT amalgamation/umbrella.cpp)
    target_compile_options(tempo_preprocessed_${edition} PRIVATE -E -P)
    list(APPEND tempo_preprocessed_objects $<TARGET_OBJECTS:tempo_preprocessed_${edition}>)
endforeach()
target_link_libraries(tempo_preprocessed_include PRIVATE tempo::tempo)
target_include_directories(tempo_preprocessed_single PRIVATE ${PROJECT_SOURCE_DIR}/single_include)
target_link_libraries(tempo_preprocessed_single PRIVATE
    Eigen3::Eigen Boost::headers nlohmann_json::nlohmann_json)
target_compile_features(tempo_preprocessed_single PRIVATE cxx_std_20)
add_test(NAME single_header_same_program
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/amalgamation/same_tokens.py
            ${tempo_preprocessed_objects})

# Consumer checks: tiny outside projects under consumer/ configured, built and run with this
# build's compiler and generator. They are built without optimisation (no build type): they prove
# the packaging, and optimising their program would only add to the umbrella's parse.
set(tempo_consumer_prefix ${PROJECT_BINARY_DIR}/consumer-prefix)
add_test(NAME consumer/install
    COMMAND ${CMAKE_COMMAND} -D BUILD_DIR=${PROJECT_BINARY_DIR} -D PREFIX=${tempo_consumer_prefix}
            -D CONFIG=$<CONFIG> -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/install.cmake)
set_tests_properties(consumer/install PROPERTIES FIXTURES_SETUP tempo_installed)

foreach(consumer IN ITEMS find_package add_subdirectory single_header)
    add_test(NAME consumer/${consumer}
        COMMAND ${CMAKE_COMMAND}
            -D SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer/${consumer}
            -D BINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer/${consumer}
            -D GENERATOR=${CMAKE_GENERATOR}
            -D MAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
            -D CXX_COMPILER=${CMAKE_CXX_COMPILER}
            -D CONFIG=
            -D PREFIX=${tempo_consumer_prefix}
            -D TEMPO_SOURCE_DIR=${PROJECT_SOURCE_DIR}
            -D TEMPO_VERSION=${PROJECT_VERSION}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
endforeach()
set_tests_properties(consumer/find_package PROPERTIES FIXTURES_REQUIRED tempo_installed)

# g++ builds everything; clang bounds constant evaluation more tightly, so the compile-time
# tables and the static suites are also checked with clang when the machine has it.
find_program(TEMPO_CLANGXX clang++)
if(TEMPO_CLANGXX)
    set(clang_umbrella ${CMAKE_CURRENT_BINARY_DIR}/clang-check/umbrella.cpp)
    file(CONFIGURE OUTPUT ${clang_umbrella} CONTENT "#include \"tempo/tempo.hpp\"\n")
    set(clang_includes "$<TARGET_PROPERTY:tempo::tempo,INTERFACE_INCLUDE_DIRECTORIES>")
    add_test(NAME static_clang
        COMMAND ${TEMPO_CLANGXX} -std=c++20 -fsyntax-only -Wall -Wextra -Wpedantic -Werror
            "-I$<JOIN:${clang_includes},;-I>"
            ${clang_umbrella} ${tempo_static_sources}
        COMMAND_EXPAND_LISTS)
endif()
