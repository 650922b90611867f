# What a demo's draw() calls: projections, GL enums as parameter choices, buffer views, shaders.
add_library(cglab_toolkit STATIC view.cpp gl_enums.cpp shader.cpp)
cglab_layer(cglab_toolkit)
target_link_libraries(cglab_toolkit PUBLIC cglab_backends)
# Where load_program finds shaders unless $CGLAB_SHADER_DIR names another folder.
target_compile_definitions(cglab_toolkit PRIVATE CGLAB_DEFAULT_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
