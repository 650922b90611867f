# The base, one folder and one library per layer; each layer uses only the ones listed before it.
# Every target includes common/, so code names a header by its folder: "app/demo.h".
#   core       errors, parameters, PNG images, framebuffer needs (no GL)
#   reference  CPU models of what GL should produce (no GL calls; GL's enum values only)
#   color      colour models, intensity steps, halftone patterns, geometric optics (no GL at all)
#   backends   contexts (OSMesa, EGL, the window module) and the glad loader
#   toolkit    what a demo's draw() calls: projections, GL enum tables, buffer views, shaders
#   geometry   meshes with normals
#   app        what a demo declares (demo.h), the CLI and the frame path
#   depth      the chapter 6 depth kit: the z-fighting plane pair, its measurement and prediction
#   lighting   the chapter 7 lighting kit: lit scene, probes against the reference, Phong shader
#   accum      glAccum on every backend (native or emulated), jitter tables, the jittered frustum
#   aa         scene anti-aliasing: the flat test scene drawn, SSAA, MSAA, the post-rendering filter
#   compare    golden comparison with OpenImageIO, a module loaded only by --compare
# The process runner the suite and the tests start demos with is in tools/.
function(cglab_layer name)
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/common)
endfunction()

add_subdirectory(core)
add_subdirectory(reference)
add_subdirectory(color)
add_subdirectory(backends)
add_subdirectory(toolkit)
add_subdirectory(geometry)
add_subdirectory(app)
add_subdirectory(depth)
add_subdirectory(lighting)
add_subdirectory(accum)
add_subdirectory(aa)
add_subdirectory(compare)
