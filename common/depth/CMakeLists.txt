# The chapter-6 depth kit: the z-fighting plane pair, what its measurement counts and predicts.
add_library(cglab_depth STATIC plane_pair.cpp)
cglab_layer(cglab_depth)
target_link_libraries(cglab_depth PUBLIC cglab_core cglab_toolkit cglab_reference)
