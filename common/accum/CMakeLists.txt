# The accumulation buffer on every backend (glAccum: native where the context has one, else a
# float32 framebuffer-object emulation behind glad's entries), the Red Book's jitter tables and
# the jittered frustum of accpersp.c, the scene demos' floor, caption and pass benchmark, and the
# table picture of the glAccum operations (accum_ops), the scene of soft_shadows.
add_library(cglab_accum STATIC accum_buffer.cpp jitter.cpp jitter_view.cpp scene_kit.cpp ops_table.cpp
            shadow_scene.cpp)
cglab_layer(cglab_accum)
target_link_libraries(cglab_accum PUBLIC cglab_app cglab_toolkit cglab_reference)
