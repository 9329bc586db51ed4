# One test executable for the executor; every *_test.cc here joins it, except regression_test.cc:
# the shipped task files over randomised trials, with the agents built as `skillagent run`
# builds them (from configs/envs/ and the policy files), which needs sa_envs beside sa_executor.
file(GLOB executor_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
list(FILTER executor_tests EXCLUDE REGEX "/regression_test\\.cc$")
sa_test(executor_test ${executor_tests} LIBS sa_executor)
sa_test(executor_regression_test ${CMAKE_CURRENT_SOURCE_DIR}/regression_test.cc
        LIBS sa_executor sa_envs)
