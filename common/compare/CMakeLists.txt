# Golden comparison with OpenImageIO (≈190 ms and 123 MB to load): a shared library that a demo
# loads only for --compare, and that the suite and the tests link.
add_library(cglab_compare SHARED compare.cpp pixel_match.cpp)
cglab_layer(cglab_compare)
target_link_libraries(cglab_compare PUBLIC cglab_core PRIVATE PkgConfig::OIIO nlohmann_json::nlohmann_json)
