# Same seed, same training whatever the thread count, on a MuJoCo env with evaluation on.
sa_test(determinism_test threads_test.cc LIBS sa_ppo sa_envs)
