# What a demo declares (demo.h) and the program every demo shares, one file per job: the command
# line (cli), what a run shows (selection), the program (render, compare, --json, --batch), the
# window session, the bench runner, the frame runner and the GL state bracket around each frame.
# --version: the project version and the commit at configure time, in one generated file.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE CGLAB_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
configure_file(version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
add_library(cglab_app STATIC cli.cpp selection.cpp program.cpp batch.cpp window_session.cpp bench_runner.cpp
                             frame_runner.cpp state_bracket.cpp ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
cglab_layer(cglab_app)
target_link_libraries(cglab_app PUBLIC cglab_backends cglab_toolkit
                      PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
# --compare loads the comparison module at run time; build it with every demo.
add_dependencies(cglab_app cglab_compare)
