# GL entry points come from a glad2 loader generated at configure time by Debian's python3-glad.
# Compatibility profile 3.0 brings framebuffer objects and multisample renderbuffers; the two ARB
# extensions keep the same calls available on drivers that report an older version. The provoking
# vertex extensions bring glProvokingVertex (core only from GL 3.2) to the shading demo.
find_program(GLAD_EXECUTABLE glad REQUIRED DOC "glad2 generator (Debian package python3-glad)")
set(GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
set(GLAD_API "gl:compatibility=3.0")
set(GLAD_EXTENSIONS "GL_ARB_framebuffer_object,GL_ARB_multisample,GL_ARB_provoking_vertex,GL_EXT_provoking_vertex")
set(GLAD_STAMP "${GLAD_API} ${GLAD_EXTENSIONS}")
if(NOT EXISTS ${GLAD_DIR}/src/gl.c OR NOT "${GLAD_STAMP}" STREQUAL "${CGLAB_GLAD_STAMP}")
  execute_process(
    COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api ${GLAD_API}
            --extensions ${GLAD_EXTENSIONS} --out-path ${GLAD_DIR} c
    RESULT_VARIABLE glad_result ERROR_VARIABLE glad_error)
  if(NOT glad_result EQUAL 0)
    message(FATAL_ERROR "glad failed to generate the GL loader: ${glad_error}")
  endif()
  set(CGLAB_GLAD_STAMP "${GLAD_STAMP}" CACHE INTERNAL "glad generator arguments")
endif()
add_library(glad STATIC ${GLAD_DIR}/src/gl.c)
target_include_directories(glad PUBLIC ${GLAD_DIR}/include)
