sa_test(envs_test physics_test.cc env_test.cc config_test.cc pretrained_test.cc agent_config_test.cc
        run_report_test.cc robustness_test.cc
        LIBS sa_envs sa_policies)
add_dependencies(envs_test skillagent)
