sa_test(envs_test physics_test.cc env_test.cc config_test.cc LIBS sa_envs)
add_dependencies(envs_test skillagent)
