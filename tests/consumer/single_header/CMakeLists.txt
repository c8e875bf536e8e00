# tempo as the single generated header: nothing of tempo but single_include/ on the include path.
cmake_minimum_required(VERSION 3.21)
project(tempo_consumer_single_header LANGUAGES CXX)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(tempo_consumer ../main.cpp)
target_compile_features(tempo_consumer PRIVATE cxx_std_20)
target_include_directories(tempo_consumer PRIVATE ${TEMPO_SOURCE_DIR}/single_include)
target_link_libraries(tempo_consumer PRIVATE Eigen3::Eigen Boost::headers nlohmann_json::nlohmann_json)

enable_testing()
add_test(NAME tempo_consumer COMMAND tempo_consumer)
