# Running demo processes: used by the suite (gallery, goldens, bench) and the tests.
add_library(cglab_process STATIC process.cpp)
target_include_directories(cglab_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cglab_process PUBLIC cglab_core)

add_library(cglab_suite_lib STATIC suite.cpp)
target_include_directories(cglab_suite_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cglab_suite_lib PUBLIC cglab_compare cglab_process cglab_core
                      PRIVATE nlohmann_json::nlohmann_json)

# docs/exercises.md from its template, the numbers from the demos' --json.
add_library(cglab_exercise_page STATIC exercise_page.cpp)
target_include_directories(cglab_exercise_page PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cglab_exercise_page PUBLIC cglab_core nlohmann_json::nlohmann_json)

# The gallery's page and report, and the exercise page as HTML (cmark-gfm, GitHub's Markdown).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CMARK_GFM REQUIRED IMPORTED_TARGET libcmark-gfm)
find_library(CMARK_GFM_EXTENSIONS cmark-gfm-extensions REQUIRED)
add_library(cglab_gallery STATIC gallery.cpp)
target_include_directories(cglab_gallery PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cglab_gallery PUBLIC cglab_suite_lib cglab_compare cglab_core
                      PRIVATE ${CMARK_GFM_EXTENSIONS} PkgConfig::CMARK_GFM nlohmann_json::nlohmann_json)

add_executable(cglab_suite cglab_suite.cpp)
target_link_libraries(cglab_suite PRIVATE cglab_suite_lib cglab_exercise_page cglab_gallery CLI11::CLI11
                      nlohmann_json::nlohmann_json)
