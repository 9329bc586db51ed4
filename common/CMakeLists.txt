sa_library(sa_common config.cc json.cc kill_point.cc)
target_link_libraries(sa_common PUBLIC yaml-cpp)
# nlohmann-json (header-only) writes and parses JSON text inside json.cc only: common/json.h does
# not include it, so its users do not compile it.
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(sa_common PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(sa_common PRIVATE SA_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}")
