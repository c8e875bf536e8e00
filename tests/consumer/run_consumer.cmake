# Configures, builds and runs the consumer project SOURCE_DIR in a fresh BINARY_DIR (cmake -P).
# Every consumer gets the same variables; --no-warn-unused-cli keeps quiet about those it ignores.
get_filename_component(name "${SOURCE_DIR}" NAME)

function(run_step what)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE result)
    if(NOT result EQUAL 0)
        message(FATAL_ERROR "consumer/${name}: ${what} failed (${result}); its output is above")
    endif()
endfunction()

set(build_config_args)
set(ctest_config_args)
if(CONFIG)
    set(build_config_args --config "${CONFIG}")
    set(ctest_config_args -C "${CONFIG}")
endif()
set(make_program_arg)
if(MAKE_PROGRAM)
    set(make_program_arg "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
endif()

file(REMOVE_RECURSE "${BINARY_DIR}")
run_step(configure "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${BINARY_DIR}" -G "${GENERATOR}"
    --no-warn-unused-cli ${make_program_arg}
    "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}"
    "-DCMAKE_BUILD_TYPE=${CONFIG}"
    "-DCMAKE_PREFIX_PATH=${PREFIX}"
    "-DTEMPO_SOURCE_DIR=${TEMPO_SOURCE_DIR}"
    "-DTEMPO_VERSION=${TEMPO_VERSION}")
run_step(build "${CMAKE_COMMAND}" --build "${BINARY_DIR}" ${build_config_args})
run_step(run "${CMAKE_CTEST_COMMAND}" --test-dir "${BINARY_DIR}" ${ctest_config_args} --output-on-failure --no-tests=error)
