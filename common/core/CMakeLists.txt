# Errors, parameters (param_limits: live edits within limits), input and output files, PNG images
# (libpng: cheap to load, unlike OpenImageIO), framebuffer needs, how messages echo what the user
# typed (user_text.h).
add_library(cglab_core STATIC params.cpp param_limits.cpp image.cpp files.cpp user_text.cpp)
cglab_layer(cglab_core)
target_link_libraries(cglab_core PUBLIC PNG::PNG)
