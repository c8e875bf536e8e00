# Installs the tempo build BUILD_DIR into a fresh PREFIX, so the find_package consumer sees exactly
# what `cmake --install` would ship today (no headers left over from earlier runs).
file(REMOVE_RECURSE "${PREFIX}")
set(config_args)
if(CONFIG)
    set(config_args --config "${CONFIG}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}" ${config_args}
    RESULT_VARIABLE result)
if(NOT result EQUAL 0)
    message(FATAL_ERROR "consumer/install: `cmake --install ${BUILD_DIR} --prefix ${PREFIX}` failed (${result})")
endif()
