# Runs COMMAND (a ;-list) and fails unless it exits with EXIT and its output (stdout and
# stderr together) matches the regular expression MATCH. Used by the command-line tests.
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(output "${out}${err}")
if(NOT status EQUAL EXIT)
    message(FATAL_ERROR "expected exit status ${EXIT}, got ${status}; output:\n${output}")
endif()
if(NOT output MATCHES "${MATCH}")
    message(FATAL_ERROR "output does not match \"${MATCH}\":\n${output}")
endif()
