# Tests mirror the code: one folder per layer they check, one executable per folder.
#   core/ reference/ geometry/ accum/ color/ compare/   the CPU side alone  (label unit)
#   app/               the base's own pieces without GL         (label unit)
#   gl/                GL behaviour against the CPU models      (label gl)
#   demos/             one file per demo, driving its own code  (label demos)
#   cli/               the demos run as a user runs them        (label cli)
#   golden/            every variant against its golden image   (labels golden, window), and the
#                      state-leak test: every variant after every other in one context (label leak)
#   soak/              a lit demo's memory over 2000 window frames (labels window, soak)
#   tools/             the suite's pieces (label unit), the gallery in chromium (label gallery)
# support/ holds what they share: a GL test context, the demo harness, the lighting test scene.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(cglab_test_support STATIC support/gl_test_context.cpp)
target_include_directories(cglab_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/demos)
# The source tree, for tests that read shaders/ and golden/ themselves.
target_compile_definitions(cglab_test_support PUBLIC CGLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(cglab_test_support PUBLIC cglab_app cglab_toolkit cglab_geometry cglab_depth cglab_lighting cglab_accum cglab_aa
                      cglab_color GTest::gtest_main)

# What the labels unit, cli and golden run, and nothing else: `make test-sanitize` builds only this
# (a test executable that is not built has no tests to list, so each unit and cli folder joins it).
add_custom_target(unit_cli_golden_tests)
get_property(demos GLOBAL PROPERTY CGLAB_DEMOS)
add_dependencies(unit_cli_golden_tests cglab_suite ${demos})

# cglab_test_folder(FOLDER LABEL [TIMEOUT]): tests/FOLDER/test_*.cpp as one executable.
function(cglab_test_folder folder label)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/test_*.cpp)
  add_executable(${folder}_tests ${sources})
  target_link_libraries(${folder}_tests PRIVATE cglab_test_support)
  gtest_discover_tests(${folder}_tests PROPERTIES LABELS ${label} TIMEOUT 120 DISCOVERY_TIMEOUT 30)
  if(label MATCHES "^(unit|cli)$")
    add_dependencies(unit_cli_golden_tests ${folder}_tests)
  endif()
endfunction()

cglab_test_folder(core unit)
cglab_test_folder(app unit)
cglab_test_folder(reference unit)
cglab_test_folder(geometry unit)
cglab_test_folder(accum unit)
cglab_test_folder(color unit)
cglab_test_folder(compare unit)
target_link_libraries(compare_tests PRIVATE cglab_compare)
cglab_test_folder(gl gl)
cglab_test_folder(demos demos)

set(CGLAB_TEST_OUT ${CMAKE_BINARY_DIR}/test-out)
file(MAKE_DIRECTORY ${CGLAB_TEST_OUT})

# The suite's own pieces (exercise page, gallery page and report) with made-up demos.
cglab_test_folder(tools unit)
target_link_libraries(tools_tests PRIVATE cglab_exercise_page cglab_gallery cglab_process nlohmann_json::nlohmann_json)
target_compile_definitions(tools_tests PRIVATE CGLAB_SCRATCH_DIR="${CGLAB_TEST_OUT}")
# The CLI of every demo: bad inputs, listings, JSON, batches, and the lighting demos' metrics.
# misreading_demo (bin/, not in the demo list) makes the programming errors a demo can make.
add_executable(misreading_demo cli/misreading_demo.cpp)
target_link_libraries(misreading_demo PRIVATE cglab_app)
cglab_test_folder(cli cli)
add_dependencies(cli_tests misreading_demo)
target_link_libraries(cli_tests PRIVATE cglab_process nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE CGLAB_BIN_DIR="${CMAKE_BINARY_DIR}/bin" CGLAB_VERSION="${PROJECT_VERSION}"
                           CGLAB_DEMO_LIST="${CMAKE_BINARY_DIR}/demos.txt"
                           CGLAB_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/golden" CGLAB_SCRATCH_DIR="${CGLAB_TEST_OUT}")

# Golden images: one process per backend loads OpenImageIO once for all its comparisons.
set(golden_args --bin ${CMAKE_BINARY_DIR}/bin --demos ${CMAKE_BINARY_DIR}/demos.txt
    --golden ${PROJECT_SOURCE_DIR}/golden --out ${CGLAB_TEST_OUT})
add_executable(golden_tests golden/golden_tests.cpp)
target_link_libraries(golden_tests PRIVATE cglab_suite_lib GTest::gtest)
add_dependencies(unit_cli_golden_tests golden_tests)
set(headless_backends)
if(CGLAB_HAVE_OSMESA)
  list(APPEND headless_backends osmesa)
endif()
if(CGLAB_HAVE_EGL)
  list(APPEND headless_backends egl)
endif()
# The wrong renders run with the goldens of the first headless backend (the one `make golden`
# renders on), in the same process per demo.
set(wrong_renders --wrong-renders ${CMAKE_CURRENT_SOURCE_DIR}/golden/wrong_renders.tsv)
foreach(backend ${headless_backends})
  add_test(NAME golden.${backend} COMMAND golden_tests ${golden_args} --backend ${backend} ${wrong_renders})
  set_tests_properties(golden.${backend} PROPERTIES LABELS golden TIMEOUT 600)
  set(wrong_renders)
endforeach()
# The same goldens on two other rasterizers (label cross): llvmpipe with 128-bit vectors and
# softpipe, each with its wrong renders. The variants softpipe cannot render (no multisampling)
# must end with the error tests/golden/cross_cannot_render_softpipe.tsv names; the pictures meant
# to differ are checked by their metrics (tests/golden/cross_metrics.tsv).
if(CGLAB_HAVE_OSMESA)
  foreach(renderer llvmpipe128 softpipe)
    set(cross_args --bin ${CMAKE_BINARY_DIR}/bin --demos ${CMAKE_BINARY_DIR}/demos.txt
        --golden ${PROJECT_SOURCE_DIR}/golden --out ${CGLAB_TEST_OUT}/cross-${renderer})
    if(renderer STREQUAL softpipe)
      set(cross_env GALLIUM_DRIVER=softpipe)
      list(APPEND cross_args --cannot-render ${CMAKE_CURRENT_SOURCE_DIR}/golden/cross_cannot_render_softpipe.tsv)
    else()
      set(cross_env LP_NATIVE_VECTOR_WIDTH=128)
    endif()
    list(APPEND cross_args --metrics ${CMAKE_CURRENT_SOURCE_DIR}/golden/cross_metrics.tsv)
    add_test(NAME cross.${renderer} COMMAND golden_tests ${cross_args} --backend osmesa
             --wrong-renders ${CMAKE_CURRENT_SOURCE_DIR}/golden/wrong_renders.tsv)
    set_tests_properties(cross.${renderer} PROPERTIES LABELS cross TIMEOUT 900 ENVIRONMENT ${cross_env})
  endforeach()
endif()

# docs/exercises.md is what its template gives with the demos as built (`make exercises` rewrites it).
add_test(NAME docs.exercises COMMAND cglab_suite ${golden_args} exercises --template ${PROJECT_SOURCE_DIR}/docs/exercises.md.in
         --page ${PROJECT_SOURCE_DIR}/docs/exercises.md --check)
set_tests_properties(docs.exercises PROPERTIES LABELS docs TIMEOUT 300)

# Every variant after every other variant of its demo in one context is the variant alone, byte
# for byte. leaky_demo (bin/, not in the demo list) leaves state behind on purpose: the proof that
# the check catches a leak when the frame runner's state bracket is switched off.
add_executable(leaky_demo golden/leaky_demo.cpp)
target_link_libraries(leaky_demo PRIVATE cglab_app)
add_dependencies(golden_tests leaky_demo)
add_test(NAME state_leaks COMMAND golden_tests ${golden_args} --state-leaks)
set_tests_properties(state_leaks PROPERTIES LABELS leak TIMEOUT 600)

# The gallery in a real headless browser: every image loads, the counts match report.json.
find_program(CHROMIUM chromium)
if(CHROMIUM)
  add_executable(gallery_browser_tests tools/gallery_browser.cpp)
  target_link_libraries(gallery_browser_tests PRIVATE cglab_process nlohmann_json::nlohmann_json GTest::gtest_main)
  target_compile_definitions(gallery_browser_tests PRIVATE CGLAB_CHROMIUM="${CHROMIUM}"
    CGLAB_SUITE="$<TARGET_FILE:cglab_suite>" CGLAB_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
    CGLAB_DEMO_LIST="${CMAKE_BINARY_DIR}/demos.txt" CGLAB_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/golden"
    CGLAB_EXERCISE_PAGE="${PROJECT_SOURCE_DIR}/docs/exercises.md" CGLAB_SCRATCH_DIR="${CGLAB_TEST_OUT}")
  # One test: the cases share one rendered gallery (a process each would render it again, racing).
  add_test(NAME gallery.browser COMMAND gallery_browser_tests)
  set_tests_properties(gallery.browser PROPERTIES LABELS gallery TIMEOUT 300)
endif()

# Every demo in a real GLX window under Xvfb, a few frames, against the same goldens.
find_program(XVFB_RUN xvfb-run)
# -noreset: by default Xvfb resets when its last client leaves, and a demo that connects during the
# reset fails ("Failed to open display"): in about half the runs of window.golden, whose demos
# connect one after the other.
set(XVFB_SERVER_ARGS "-screen 0 1280x1024x24 -noreset")
if(CGLAB_HAVE_WINDOW AND XVFB_RUN)
  add_test(NAME window.golden COMMAND ${XVFB_RUN} -a -s ${XVFB_SERVER_ARGS}
           $<TARGET_FILE:golden_tests> ${golden_args} --backend window)
  # One Xvfb test at a time: two `xvfb-run -a` started together can pick the same display number.
  set_tests_properties(window.golden PROPERTIES LABELS window TIMEOUT 600 RESOURCE_LOCK xvfb_run)
  # A lit demo's memory after 2000 window frames against after 200 (soak/soak_test.cpp).
  add_executable(soak_tests soak/soak_test.cpp)
  target_link_libraries(soak_tests PRIVATE cglab_test_support)
  add_test(NAME window.soak COMMAND ${XVFB_RUN} -a -s ${XVFB_SERVER_ARGS} $<TARGET_FILE:soak_tests>)
  set_tests_properties(window.soak PROPERTIES LABELS "window;soak" TIMEOUT 600 RESOURCE_LOCK xvfb_run)
  # msaa with the window's multisampled default framebuffer (target=default), which OSMesa and EGL lack.
  add_test(NAME window.msaa_default_framebuffer COMMAND ${XVFB_RUN} -a -s ${XVFB_SERVER_ARGS}
           $<TARGET_FILE:cli_tests> --gtest_filter=MsaaWindow.*)
  set_tests_properties(window.msaa_default_framebuffer PROPERTIES LABELS window TIMEOUT 600 RESOURCE_LOCK xvfb_run)
  # The frame of the wider window (panel beside it) against --size and the headless picture; the
  # whole window as the X server shows it (Xlib).
  find_package(X11 REQUIRED)
  add_executable(window_tests window/test_window.cpp)
  target_link_libraries(window_tests PRIVATE cglab_process cglab_core X11::X11 GTest::gtest_main)
  target_compile_definitions(window_tests PRIVATE CGLAB_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
                             CGLAB_SCRATCH_DIR="${CGLAB_TEST_OUT}")
  add_test(NAME window.frame COMMAND ${XVFB_RUN} -a -s ${XVFB_SERVER_ARGS} $<TARGET_FILE:window_tests>)
  set_tests_properties(window.frame PROPERTIES LABELS window TIMEOUT 600 RESOURCE_LOCK xvfb_run)
endif()

# The code style of .clang-format, on every tracked C/C++ file.
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME format COMMAND sh -c "git ls-files -z '*.cpp' '*.h' '*.c' | xargs -0 ${CLANG_FORMAT} --dry-run -Werror"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(format PROPERTIES LABELS format TIMEOUT 120)
endif()
