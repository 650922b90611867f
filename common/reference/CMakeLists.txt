# CPU models of what GL should produce, to test real pixels against. No GL calls.
add_library(cglab_reference STATIC lighting_model.cpp)
cglab_layer(cglab_reference)
target_link_libraries(cglab_reference PUBLIC glad)  # GL's enum values (GL_KEEP, ...), never its functions
