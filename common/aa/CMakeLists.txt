# Scene anti-aliasing on GL: the flat test scene drawn, the work of a draw counted by queries,
# supersampling into a large framebuffer object, a multisample framebuffer object resolved by a
# blit, and the post-rendering filter (luma contrast edges, smoothing along them).
add_library(cglab_aa STATIC flat_scene.cpp test_frame.cpp work_counter.cpp supersample.cpp multisample.cpp post_filter.cpp)
cglab_layer(cglab_aa)
target_link_libraries(cglab_aa PUBLIC cglab_app cglab_toolkit cglab_reference)
