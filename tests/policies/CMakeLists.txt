sa_test(policies_test mlp_test.cc policy_test.cc policy_controller_test.cc alloc_counter.cc
        LIBS sa_policies)
