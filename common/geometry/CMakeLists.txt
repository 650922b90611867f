# Meshes with normals drawn through vertex arrays; exact surfaces and their tessellations.
add_library(cglab_geometry STATIC mesh.cpp normals.cpp surface.cpp exact_render.cpp)
cglab_layer(cglab_geometry)
target_link_libraries(cglab_geometry PUBLIC cglab_backends cglab_reference)
