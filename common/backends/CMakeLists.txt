# Contexts and the GL loader. No GL library is linked: glad loads GL through the backend's
# GetProcAddress, and each backend loads its own library at run time (dlopen).
add_library(cglab_backends STATIC registry.cpp gl.cpp crash_guard.cpp)
cglab_layer(cglab_backends)
target_link_libraries(cglab_backends PUBLIC cglab_core glad ${CMAKE_DL_LIBS})
if(CGLAB_HAVE_OSMESA)
  target_sources(cglab_backends PRIVATE osmesa.cpp)
  target_include_directories(cglab_backends PRIVATE ${OSMESA_INCLUDE_DIRS})
  target_compile_definitions(cglab_backends PUBLIC CGLAB_HAVE_OSMESA)
endif()
if(CGLAB_HAVE_EGL)
  target_sources(cglab_backends PRIVATE egl.cpp)
  target_include_directories(cglab_backends PRIVATE ${EGL_INCLUDE_DIRS})
  target_compile_definitions(cglab_backends PUBLIC CGLAB_HAVE_EGL)
endif()

# The window backend: GLFW and the Dear ImGui panel, loaded only by --backend window. Debian's
# libimgui ships the OpenGL2 backend precompiled against libOpenGL, so only this module links it.
if(CGLAB_HAVE_WINDOW)
  target_compile_definitions(cglab_backends PUBLIC CGLAB_HAVE_WINDOW)
  add_library(cglab_window MODULE window.cpp)
  cglab_layer(cglab_window)
  set_target_properties(cglab_window PROPERTIES PREFIX "lib")
  target_link_libraries(cglab_window PRIVATE cglab_core glfw PkgConfig::IMGUI OpenGL::OpenGL)
  add_dependencies(cglab_backends cglab_window)
endif()
