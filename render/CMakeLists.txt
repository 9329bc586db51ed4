# Offscreen rendering to PNG (hidden GLFW window, MuJoCo's OpenGL renderer, Debian's liblodepng).
# Optional: skipped when glfw or lodepng is missing at configure time. Consumers test
# SA_HAVE_RENDER (a PUBLIC compile definition) before using it.
find_library(SA_LODEPNG_LIBRARY NAMES lodepng)
find_path(SA_LODEPNG_INCLUDE_DIR NAMES lodepng.h)
if(TARGET glfw AND SA_LODEPNG_LIBRARY AND SA_LODEPNG_INCLUDE_DIR)
  sa_library(sa_render offscreen_renderer.cc)
  target_include_directories(sa_render PRIVATE ${SA_LODEPNG_INCLUDE_DIR})
  target_link_libraries(sa_render PUBLIC mujoco::mujoco sa_common PRIVATE glfw ${SA_LODEPNG_LIBRARY})
  target_compile_definitions(sa_render PUBLIC SA_HAVE_RENDER=1)
else()
  message(STATUS "sa_render disabled (needs glfw3 and lodepng: libglfw3-dev liblodepng-dev)")
endif()
