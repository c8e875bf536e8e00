# CLI11 is for the command-line tool; the other examples build without it.
find_package(CLI11 CONFIG QUIET)

file(GLOB tempo_example_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source IN LISTS tempo_example_sources)
    cmake_path(GET source STEM stem)
    # examples/tempo.cpp (the command line) would clash with the library target.
    if(TARGET ${stem})
        set(target ${stem}_cli)
    else()
        set(target ${stem})
    endif()
    add_executable(${target} ${source})
    set_target_properties(${target} PROPERTIES OUTPUT_NAME ${stem})
    target_link_libraries(${target} PRIVATE tempo::tempo tempo_warnings tempo_bimacs_data)
    if(CLI11_FOUND)
        target_link_libraries(${target} PRIVATE CLI11::CLI11)
    endif()
endforeach()
