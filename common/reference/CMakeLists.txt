# CPU models of what GL should produce, to test real pixels against. No GL calls.
add_library(cglab_reference STATIC lighting_model.cpp box_filter.cpp aa_test_scene.cpp planar_shadow.cpp)
cglab_layer(cglab_reference)
target_link_libraries(cglab_reference PUBLIC glad cglab_core)  # GL's enum values (GL_KEEP, ...), never its functions
