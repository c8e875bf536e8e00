# tempo, the command line (bin/tempo): main.cpp dispatches, one file per subcommand, cli.hpp/.cpp
# what they share. A new subcommand is one more file in this list, declared and registered in
# main.cpp.
#
# An ON option that quietly built nothing would also drop the command-line tests from CI
# unnoticed, so a missing CLI11 stops the configuration.
find_package(CLI11 CONFIG QUIET)
if(NOT CLI11_FOUND)
    message(FATAL_ERROR "The tempo command line needs CLI11, which was not found: install it (Debian: "
                        "libcli11-dev; scripts/setup does) or configure with -DTEMPO_BUILD_CLI=OFF")
endif()

add_executable(tempo_cli main.cpp cli.cpp plan.cpp assignments.cpp evaluate.cpp inspect.cpp modes.cpp
    networks.cpp)
# The target `tempo` is the library. Every file parses CLI11, Eigen and most of the library, and
# the subcommands instantiate the same pipeline: compiled one by one they took over 3 times the
# CPU of the single file they were split from (350 s against 110 s, g++ -O2), as one unity
# translation unit the same 110 s. So they are compiled as one, however many subcommands there
# are (a batch size of 0: no limit). Each subcommand file keeps its internals in a namespace of
# its own, so that no two files clash.
set_target_properties(tempo_cli PROPERTIES
    OUTPUT_NAME tempo
    UNITY_BUILD ON
    UNITY_BUILD_MODE BATCH
    UNITY_BUILD_BATCH_SIZE 0)
target_link_libraries(tempo_cli PRIVATE tempo::tempo CLI11::CLI11 tempo_warnings)

if(TEMPO_INSTALL)
    install(TARGETS tempo_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

if(TEMPO_BUILD_TESTS AND NOT TEMPO_UNIT_TESTS_ONLY)
    add_subdirectory(tests)
endif()
