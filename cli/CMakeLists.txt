file(GLOB verb_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/verb_*.cc)
file(GLOB helper_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_common.cc)
add_executable(skillagent main.cc ${verb_sources} ${helper_sources})
target_include_directories(skillagent PRIVATE ${PROJECT_SOURCE_DIR})
# CLI11 is header-only and every verb includes it: parsed once for the whole target.
target_precompile_headers(skillagent PRIVATE <CLI/CLI.hpp>)
target_link_libraries(skillagent PRIVATE sa_common sa_policies sa_skills sa_envs sa_ppo sa_export
                      sa_robots sa_executor CLI11::CLI11 mujoco::mujoco)
# The one optional component: rendering needs glfw3 and lodepng (render/CMakeLists.txt); without
# them `render` and `--video` say so (cli/video_common.cc, SA_HAVE_RENDER).
if(TARGET sa_render)
  target_link_libraries(skillagent PRIVATE sa_render)
endif()
