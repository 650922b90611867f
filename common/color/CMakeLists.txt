# Colour models, intensity steps, halftone patterns and geometric optics (lecture 7.1) as CPU code:
# what the colour demos draw and what their tests check real pixels against, and the geometry, texts
# and checks of their pictures (model_pictures, halftone_picture, optics_diagrams). No GL calls.
add_library(cglab_color STATIC color_models.cpp intensity.cpp halftone.cpp optics.cpp model_pictures.cpp halftone_picture.cpp
            optics_diagrams.cpp)
cglab_layer(cglab_color)
target_link_libraries(cglab_color PUBLIC cglab_core)
