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

add_executable(cglab_suite cglab_suite.cpp)
target_link_libraries(cglab_suite PRIVATE cglab_suite_lib cglab_exercise_page CLI11::CLI11 nlohmann_json::nlohmann_json)
