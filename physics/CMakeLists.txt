# MuJoCo constraint parametrisation in physical units (N/m, N s/m), shared by envs/ and executor/.
sa_library(sa_physics compliance.cc)
target_link_libraries(sa_physics PUBLIC mujoco::mujoco)
