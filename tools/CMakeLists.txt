add_library(cglab_suite_lib STATIC suite.cpp)
target_include_directories(cglab_suite_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cglab_suite_lib PUBLIC cglab_compare cglab_process cglab_image
                      PRIVATE nlohmann_json::nlohmann_json)

add_executable(cglab_suite cglab_suite.cpp)
target_link_libraries(cglab_suite PRIVATE cglab_suite_lib CLI11::CLI11 nlohmann_json::nlohmann_json)
