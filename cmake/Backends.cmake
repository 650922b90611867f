# Each backend is built where its headers are found; its library is loaded at run time (dlopen),
# so a headless render never loads GLFW or X11 and a missing library is a clear runtime error.

pkg_check_modules(OSMESA IMPORTED_TARGET GLOBAL osmesa)
pkg_check_modules(EGL IMPORTED_TARGET GLOBAL egl)
find_package(glfw3 3.3 QUIET)
pkg_check_modules(IMGUI IMPORTED_TARGET GLOBAL imgui)
find_package(OpenGL COMPONENTS OpenGL)

set(CGLAB_HAVE_OSMESA ${OSMESA_FOUND})
set(CGLAB_HAVE_EGL ${EGL_FOUND})
if(glfw3_FOUND AND IMGUI_FOUND AND TARGET OpenGL::OpenGL)
  set(CGLAB_HAVE_WINDOW TRUE)
else()
  set(CGLAB_HAVE_WINDOW FALSE)
endif()
if(NOT CGLAB_HAVE_OSMESA AND NOT CGLAB_HAVE_EGL)
  message(FATAL_ERROR "cglab needs at least one headless backend: install libosmesa6-dev or libegl-dev")
endif()
message(STATUS "cglab backends: osmesa=${CGLAB_HAVE_OSMESA} egl=${CGLAB_HAVE_EGL} window=${CGLAB_HAVE_WINDOW}")
