# One program per file; the command line has a folder of its own (tempo/, added by the top level).
file(GLOB tempo_example_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source IN LISTS tempo_example_sources)
    cmake_path(GET source STEM stem)
    add_executable(${stem} ${source})
    target_link_libraries(${stem} PRIVATE tempo::tempo tempo_warnings tempo_bimacs_data)
endforeach()
