find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: one file per piece of common/ and per demo with a CPU model (tests/test_<name>.cpp).
file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(unit_tests ${unit_sources} gl_test_context.cpp)
target_include_directories(unit_tests PRIVATE ${CMAKE_SOURCE_DIR}/common ${CMAKE_SOURCE_DIR}/demos)
target_link_libraries(unit_tests PRIVATE cglab_core GTest::gtest_main)
gtest_discover_tests(unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)
