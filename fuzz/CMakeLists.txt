# libFuzzer targets, one per harness of harnesses.hpp, with AddressSanitizer and
# UndefinedBehaviorSanitizer; they need clang (scripts/fuzz configures and runs them). The
# stored corpora are replayed by the ordinary test suite (tests/unit-fuzz-corpus.cpp).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TEMPO_BUILD_FUZZERS needs clang (libFuzzer): configure with "
                        "-DCMAKE_CXX_COMPILER=clang++, as scripts/fuzz does")
endif()
set(tempo_fuzz_harnesses
    demonstrations_json timing_models_json degree_table_json plan_json assignments_json
    bimacs_take_json segments_csv manifest_csv pipeline_from_json qp_solver allen_network)
foreach(name IN LISTS tempo_fuzz_harnesses)
    add_executable(fuzz_${name} fuzz_target.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE TEMPO_FUZZ_HARNESS="${name}")
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined
                                                -fno-sanitize-recover=all)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_${name} PRIVATE tempo::tempo tempo_warnings)
endforeach()
