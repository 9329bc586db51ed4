sa_test(policies_test mlp_test.cc mlp_rest_test.cc policy_test.cc policy_controller_test.cc checksum_test.cc
        LIBS sa_policies sa_alloc_counter)
