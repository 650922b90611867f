# cglab_add_demo(NAME): one registration line per demo. Builds demos/NAME.cpp into bin/NAME and
# records it in the demo list that the suite, the gallery and the tests read.
set_property(GLOBAL PROPERTY CGLAB_DEMOS "")
function(cglab_add_demo name)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  # Every layer a demo may call; static libraries, so a demo carries only what it uses.
  target_link_libraries(${name} PRIVATE cglab_app cglab_toolkit cglab_geometry cglab_depth cglab_lighting cglab_accum cglab_aa
                        cglab_color)
  set_property(GLOBAL APPEND PROPERTY CGLAB_DEMOS ${name})
endfunction()

# Writes build/demos.txt (one demo name per line) once every demo is registered.
function(cglab_write_demo_list)
  get_property(demos GLOBAL PROPERTY CGLAB_DEMOS)
  list(JOIN demos "\n" text)
  file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/demos.txt CONTENT "${text}\n")
endfunction()
