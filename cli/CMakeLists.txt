file(GLOB verb_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/verb_*.cc)
file(GLOB helper_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_common.cc)
add_executable(skillagent main.cc ${verb_sources} ${helper_sources})
target_include_directories(skillagent PRIVATE ${PROJECT_SOURCE_DIR})
# CLI11 is header-only and every verb includes it: parsed once for the whole target.
target_precompile_headers(skillagent PRIVATE <CLI/CLI.hpp>)
target_link_libraries(skillagent PRIVATE sa_common CLI11::CLI11 mujoco::mujoco)
# Link every component library that exists.
foreach(lib sa_policies sa_envs sa_ppo sa_export sa_skills sa_robots sa_render sa_executor)
  if(TARGET ${lib})
    target_link_libraries(skillagent PRIVATE ${lib})
  endif()
endforeach()
