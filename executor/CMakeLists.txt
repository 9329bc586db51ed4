# The skill executor (paper sections 4.3, 5, 6): task models -> skill agents -> hand targets ->
# IK -> joint PD with gravity compensation, on a robot + scene model in MuJoCo. Uses skills,
# policies and robots; never envs or ppo (docs/architecture.md, the dependency direction).
file(GLOB executor_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
sa_library(sa_executor ${executor_sources})
target_link_libraries(sa_executor PUBLIC sa_common sa_skills sa_policies sa_robots sa_physics mujoco::mujoco
                      Eigen3::Eigen)
sa_openmp(sa_executor)
