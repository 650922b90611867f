# What a demo declares (demo.h), the CLI every demo shares, and the frame path.
add_library(cglab_app STATIC run_demo.cpp bench_runner.cpp frame_runner.cpp)
cglab_layer(cglab_app)
target_link_libraries(cglab_app PUBLIC cglab_backends cglab_toolkit PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
# --compare loads the comparison module at run time; build it with every demo.
add_dependencies(cglab_app cglab_compare)
