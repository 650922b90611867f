# The baseline of the render-process benchmark (make bench): a bare OSMesa program.
if(CGLAB_HAVE_OSMESA)
  add_executable(bare_osmesa bare_osmesa.c)
  target_link_libraries(bare_osmesa PRIVATE PkgConfig::OSMESA)
endif()
