# Errors, parameters, PNG images (libpng: cheap to load, unlike OpenImageIO), framebuffer needs.
add_library(cglab_core STATIC params.cpp image.cpp)
cglab_layer(cglab_core)
target_link_libraries(cglab_core PUBLIC PNG::PNG)
