# Bad input through the command line (exit code and message), and every shipped config under
# configs/ loading with its loader.
sa_test(cli_bad_input_test bad_input_test.cc LIBS sa_common)
add_dependencies(cli_bad_input_test skillagent)

sa_test(shipped_configs_test shipped_configs_test.cc LIBS sa_envs sa_ppo sa_robots)
if(TARGET sa_executor)
  target_link_libraries(shipped_configs_test PRIVATE sa_executor)
  target_compile_definitions(shipped_configs_test PRIVATE SA_HAVE_EXECUTOR=1)
endif()

# Environment faults (read-only folder, full disk) and SIGINT/SIGTERM through the command line.
sa_test(cli_reliability_test reliability_test.cc LIBS sa_ppo)
add_dependencies(cli_reliability_test skillagent)

# --json output read back (common/json.h Json::Parse) and the list options' bad-item message.
sa_test(cli_json_test json_cli_test.cc LIBS sa_common)
add_dependencies(cli_json_test skillagent)

# --precision float64|float32 (eval, run) and bench policy's two paths through the command line.
sa_test(cli_precision_test precision_cli_test.cc LIBS sa_common)
add_dependencies(cli_precision_test skillagent sa_alloc_counter_preload)
target_compile_definitions(cli_precision_test PRIVATE
  SA_ALLOC_PRELOAD="$<TARGET_FILE:sa_alloc_counter_preload>")

# A PC1-PC1 policy is evaluated only where its action (action.residual) means the same.
sa_test(cli_residual_test residual_cli_test.cc LIBS sa_common)
add_dependencies(cli_residual_test skillagent)
