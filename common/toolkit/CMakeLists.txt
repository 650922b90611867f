# What a demo's draw() calls: projections, GL enums as parameter choices, buffer views, shaders,
# read-back, text (FreeType and DejaVu Sans).
add_library(cglab_toolkit STATIC view.cpp gl_enums.cpp shader.cpp text.cpp readback.cpp)
cglab_layer(cglab_toolkit)
find_package(Freetype REQUIRED)
target_link_libraries(cglab_toolkit PUBLIC cglab_backends PRIVATE Freetype::Freetype)
# Where load_program finds shaders unless $CGLAB_SHADER_DIR names another folder.
target_compile_definitions(cglab_toolkit PRIVATE CGLAB_DEFAULT_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
