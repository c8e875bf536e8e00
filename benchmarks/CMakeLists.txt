find_package(benchmark REQUIRED)

if(NOT tempo_multi_config AND NOT CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
    message(WARNING "Benchmarks in a '${CMAKE_BUILD_TYPE}' build measure unoptimised code; "
                    "scripts/bench builds them in Release")
endif()

# One program per file; Google Benchmark's own main drives them all.
file(GLOB tempo_benchmark_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source IN LISTS tempo_benchmark_sources)
    cmake_path(GET source STEM stem)
    add_executable(bench_${stem} ${source})
    target_link_libraries(bench_${stem} PRIVATE
        tempo::tempo benchmark::benchmark benchmark::benchmark_main tempo_warnings tempo_bimacs_data)
endforeach()
