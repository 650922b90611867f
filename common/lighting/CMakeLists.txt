# The chapter 7 lighting kit: the demos' base (LitDemo), the lit scene and its parameters, GL's
# lighting state read back, probes of the drawn spheres against the CPU reference, the per-pixel
# Phong shader; the shading demo's scene, its overlays, labels and measurements.
add_library(cglab_lighting STATIC lit_demo.cpp lit_scene.cpp gl_state.cpp probe.cpp phong_shader.cpp shading_scene.cpp
            shading_views.cpp)
cglab_layer(cglab_lighting)
target_link_libraries(cglab_lighting PUBLIC cglab_app cglab_toolkit cglab_geometry cglab_reference)
