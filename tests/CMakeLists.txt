find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: one file per piece of common/ and per demo with a CPU model (tests/test_<name>.cpp).
file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(unit_tests ${unit_sources} gl_test_context.cpp)
target_include_directories(unit_tests PRIVATE ${CMAKE_SOURCE_DIR}/common ${CMAKE_SOURCE_DIR}/demos)
target_link_libraries(unit_tests PRIVATE cglab_core GTest::gtest_main)
gtest_discover_tests(unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)

set(CGLAB_TEST_OUT ${CMAKE_BINARY_DIR}/test-out)
file(MAKE_DIRECTORY ${CGLAB_TEST_OUT})
set(golden_args --bin ${CMAKE_BINARY_DIR}/bin --demos ${CMAKE_BINARY_DIR}/demos.txt
    --golden ${CMAKE_SOURCE_DIR}/golden --out ${CGLAB_TEST_OUT})

# The CLI of every demo: bad inputs, listings, JSON (label cli).
add_executable(cli_tests cli_tests.cpp)
target_link_libraries(cli_tests PRIVATE cglab_process cglab_image nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE CGLAB_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
                           CGLAB_DEMO_LIST="${CMAKE_BINARY_DIR}/demos.txt"
                           CGLAB_GOLDEN_DIR="${CMAKE_SOURCE_DIR}/golden" CGLAB_SCRATCH_DIR="${CGLAB_TEST_OUT}")
gtest_discover_tests(cli_tests PROPERTIES LABELS cli TIMEOUT 120 DISCOVERY_TIMEOUT 30)

# Golden images: one process per backend loads OpenImageIO once for all its comparisons.
add_executable(golden_tests golden_tests.cpp)
target_link_libraries(golden_tests PRIVATE cglab_suite_lib GTest::gtest)
set(headless_backends)
if(CGLAB_HAVE_OSMESA)
  list(APPEND headless_backends osmesa)
endif()
if(CGLAB_HAVE_EGL)
  list(APPEND headless_backends egl)
endif()
foreach(backend ${headless_backends})
  add_test(NAME golden.${backend} COMMAND golden_tests ${golden_args} --backend ${backend})
  set_tests_properties(golden.${backend} PROPERTIES LABELS golden TIMEOUT 600)
endforeach()
add_test(NAME golden.wrong_renders COMMAND golden_tests ${golden_args}
         --wrong-renders ${CMAKE_SOURCE_DIR}/tests/wrong_renders.tsv)
set_tests_properties(golden.wrong_renders PROPERTIES LABELS golden TIMEOUT 600)

# Every demo in a real GLX window under Xvfb, a few frames, against the same goldens.
find_program(XVFB_RUN xvfb-run)
if(CGLAB_HAVE_WINDOW AND XVFB_RUN)
  add_test(NAME window.golden COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24"
           $<TARGET_FILE:golden_tests> ${golden_args} --backend window)
  set_tests_properties(window.golden PROPERTIES LABELS window TIMEOUT 600)
endif()
