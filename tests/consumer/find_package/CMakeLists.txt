# tempo as an installed package: run_consumer.cmake points CMAKE_PREFIX_PATH at a fresh install.
cmake_minimum_required(VERSION 3.21)
project(tempo_consumer_find_package LANGUAGES CXX)

# EXACT exercises the installed version file as well as the config.
find_package(tempo ${TEMPO_VERSION} EXACT CONFIG REQUIRED)

add_executable(tempo_consumer ../main.cpp)
target_link_libraries(tempo_consumer PRIVATE tempo::tempo)

enable_testing()
add_test(NAME tempo_consumer COMMAND tempo_consumer)
