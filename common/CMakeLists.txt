sa_library(sa_common config.cc json.cc kill_point.cc)
target_link_libraries(sa_common PUBLIC yaml-cpp)
target_compile_definitions(sa_common PRIVATE SA_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}")
