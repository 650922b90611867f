# What a demo declares (demo.h) and the program every demo shares, one file per job: the command
# line (cli), what a run shows (selection), the program (render, compare, --json, --batch), the
# window session, the bench runner, the frame runner and the GL state bracket around each frame.
add_library(cglab_app STATIC cli.cpp selection.cpp program.cpp batch.cpp window_session.cpp bench_runner.cpp
                             frame_runner.cpp state_bracket.cpp)
cglab_layer(cglab_app)
target_link_libraries(cglab_app PUBLIC cglab_backends cglab_toolkit
                      PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
# --compare loads the comparison module at run time; build it with every demo.
add_dependencies(cglab_app cglab_compare)
