sa_test(common_test config_test.cc LIBS sa_common)
