# Read by ctest before it tests (a TEST_INCLUDE_FILES entry) where TEMPO_TESTS_PER_SUITE is on:
# one test per doctest suite of the unit-test binary, and one for any test case outside every
# suite, instead of one per test case. The sanitizer build wants this: there a process costs
# far more to start and end (shadow memory, the leak scan at exit), and the test cases of a
# suite share what they cache (learned models, loaded data) only within one process.
#
# Set by the generated file that includes this one: TEMPO_UNIT_TEST_EXECUTABLE and
# TEMPO_UNIT_TEST_DIRECTORY.
execute_process(COMMAND "${TEMPO_UNIT_TEST_EXECUTABLE}" --list-test-suites --reporters=xml
    OUTPUT_VARIABLE listing ERROR_VARIABLE listing_errors RESULT_VARIABLE status)
if(NOT status EQUAL 0)
    # A test that fails the same way, so that the run reports it rather than testing nothing.
    add_test([==[unit/listing the test suites]==] "${TEMPO_UNIT_TEST_EXECUTABLE}" --list-test-suites)
    return()
endif()
string(REGEX MATCHALL "<TestSuite name=\"[^\"]+\"/>" entries "${listing}")
set(suites)
foreach(entry IN LISTS entries)
    string(REGEX REPLACE "<TestSuite name=\"([^\"]+)\"/>" "\\1" suite "${entry}")
    # doctest filters are lists of wildcard patterns: a suite name with one of these characters
    # would select other suites too.
    if(suite MATCHES "[,*?&<>\"]")
        message(FATAL_ERROR "unit_suites.cmake: the suite name '${suite}' cannot be a doctest filter")
    endif()
    add_test("unit/${suite}" "${TEMPO_UNIT_TEST_EXECUTABLE}" "--test-suite=${suite}")
    set_tests_properties("unit/${suite}" PROPERTIES WORKING_DIRECTORY "${TEMPO_UNIT_TEST_DIRECTORY}")
    list(APPEND suites "${suite}")
endforeach()
list(JOIN suites "," every_suite)
add_test([==[unit/outside every suite]==] "${TEMPO_UNIT_TEST_EXECUTABLE}" "--test-suite-exclude=${every_suite}")
set_tests_properties([==[unit/outside every suite]==] PROPERTIES WORKING_DIRECTORY "${TEMPO_UNIT_TEST_DIRECTORY}")
