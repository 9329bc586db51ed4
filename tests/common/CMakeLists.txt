sa_test(common_test config_test.cc LIBS sa_common)
sa_test(json_test json_test.cc LIBS sa_common)
sa_test(rng_test rng_test.cc LIBS sa_common)
