# tempo vendored into a larger project with add_subdirectory.
cmake_minimum_required(VERSION 3.21)
project(tempo_consumer_add_subdirectory LANGUAGES CXX)

add_subdirectory(${TEMPO_SOURCE_DIR} tempo)

# A consumer must get the library alone: none of tempo's tests, examples or benchmarks, and no
# warning flags forced onto its own code.
get_property(tempo_subdirectories DIRECTORY ${TEMPO_SOURCE_DIR} PROPERTY SUBDIRECTORIES)
if(tempo_subdirectories)
    message(FATAL_ERROR "add_subdirectory(tempo) also added: ${tempo_subdirectories}")
endif()
get_target_property(tempo_options tempo INTERFACE_COMPILE_OPTIONS)
if(tempo_options)
    message(FATAL_ERROR "tempo::tempo forces compile options on consumers: ${tempo_options}")
endif()

add_executable(tempo_consumer ../main.cpp)
target_link_libraries(tempo_consumer PRIVATE tempo::tempo)

enable_testing()
add_test(NAME tempo_consumer COMMAND tempo_consumer)
