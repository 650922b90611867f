# Meshes with normals, drawn through vertex arrays.
add_library(cglab_geometry STATIC mesh.cpp)
cglab_layer(cglab_geometry)
target_link_libraries(cglab_geometry PUBLIC cglab_backends)
