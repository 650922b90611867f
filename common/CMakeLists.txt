# Parameters: shared by the core and the window module (whose panel edits them).
add_library(cglab_params STATIC params.cpp)
target_include_directories(cglab_params PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# What every demo links: CLI, frame path, headless backends. No GL library: glad loads GL through
# the backend's GetProcAddress, and each backend loads its own library at run time.
# Frames as PNG files (libpng: cheap to load, unlike OpenImageIO).
add_library(cglab_image STATIC image.cpp)
target_link_libraries(cglab_image PUBLIC cglab_params PNG::PNG)

add_library(cglab_core STATIC run_demo.cpp scene.cpp backends.cpp gl.cpp gl_choices.cpp view.cpp
            lighting_model.cpp lighting_gl.cpp lighting_check.cpp lit_geometry.cpp shader.cpp phong_shader.cpp
            lighting_demo.cpp)
# Where load_program finds shaders unless $CGLAB_SHADER_DIR names another folder.
target_compile_definitions(cglab_core PRIVATE CGLAB_DEFAULT_SHADER_DIR="${CMAKE_SOURCE_DIR}/shaders")
target_link_libraries(cglab_core PUBLIC cglab_image glad ${CMAKE_DL_LIBS}
                      PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
if(CGLAB_HAVE_OSMESA)
  target_sources(cglab_core PRIVATE backend_osmesa.cpp)
  target_include_directories(cglab_core PRIVATE ${OSMESA_INCLUDE_DIRS})
  target_compile_definitions(cglab_core PUBLIC CGLAB_HAVE_OSMESA)
endif()
if(CGLAB_HAVE_EGL)
  target_sources(cglab_core PRIVATE backend_egl.cpp)
  target_include_directories(cglab_core PRIVATE ${EGL_INCLUDE_DIRS})
  target_compile_definitions(cglab_core PUBLIC CGLAB_HAVE_EGL)
endif()

# The window backend: GLFW and the Dear ImGui panel, loaded only by --backend window. Debian's
# libimgui ships the OpenGL2 backend precompiled against libOpenGL, so only this module links it.
if(CGLAB_HAVE_WINDOW)
  target_compile_definitions(cglab_core PUBLIC CGLAB_HAVE_WINDOW)
  add_library(cglab_window MODULE backend_glfw.cpp)
  set_target_properties(cglab_window PROPERTIES PREFIX "lib")
  target_link_libraries(cglab_window PRIVATE cglab_params glfw PkgConfig::IMGUI OpenGL::OpenGL)
  add_dependencies(cglab_core cglab_window)
endif()

# Golden comparison with OpenImageIO, loaded by --compare and linked by the suite and the tests.
add_library(cglab_compare SHARED compare.cpp)
target_include_directories(cglab_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cglab_compare PUBLIC cglab_image PRIVATE PkgConfig::OIIO nlohmann_json::nlohmann_json)
add_dependencies(cglab_core cglab_compare)

# Running demo processes: used by the suite (gallery, goldens, bench) and the tests.
add_library(cglab_process STATIC process.cpp)
target_include_directories(cglab_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
