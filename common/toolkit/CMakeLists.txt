# What a demo's draw() calls: projections, GL enums with their names, shapes, buffer read-back and
# views, plots, shaders, text (FreeType and DejaVu Sans) and labels that measurements leave out.
add_library(cglab_toolkit STATIC view.cpp gl_enums.cpp shapes.cpp readback.cpp plot.cpp shader.cpp text.cpp labels.cpp)
cglab_layer(cglab_toolkit)
find_package(Freetype REQUIRED)
target_link_libraries(cglab_toolkit PUBLIC cglab_backends PRIVATE Freetype::Freetype)
# Where load_program finds shaders unless $CGLAB_SHADER_DIR names another folder.
target_compile_definitions(cglab_toolkit PRIVATE CGLAB_DEFAULT_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
