sa_library(sa_envs scene.cc env_config.cc contact_env.cc direction_env.cc pr_pr.cc rv_rv.cc pc1_pc1.cc factory.cc
           vec_env.cc baselines.cc evaluate.cc)
target_link_libraries(sa_envs PUBLIC sa_common sa_skills sa_physics mujoco::mujoco Eigen3::Eigen)
sa_openmp(sa_envs)
