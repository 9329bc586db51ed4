# Bad input through the command line (exit code and message), and every shipped config under
# configs/ loading with its loader.
sa_test(cli_bad_input_test bad_input_test.cc LIBS sa_common)
add_dependencies(cli_bad_input_test skillagent)

sa_test(shipped_configs_test shipped_configs_test.cc LIBS sa_envs sa_ppo sa_robots sa_executor)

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

# The numeric options' validator and the check that no numeric option lacks a range.
sa_test(cli_options_test options_test.cc ${PROJECT_SOURCE_DIR}/cli/options_common.cc
  LIBS sa_common CLI11::CLI11)

# Every command's numeric flags (nan, inf, negative, huge) and `--json -` (stdout holds the JSON
# alone) through the command line; the commands and ranges from `skillagent flags --json`.
sa_test(cli_numeric_flags_test numeric_flags_test.cc LIBS sa_common)
add_dependencies(cli_numeric_flags_test skillagent)
sa_test(cli_json_stdout_test json_stdout_test.cc LIBS sa_common)
add_dependencies(cli_json_stdout_test skillagent)

# Missing, dangling or looping links, no permission, a directory: exit 2 naming the path, for
# every file option (configs, policies, checkpoints, task and robot files).
sa_test(cli_unreadable_path_test unreadable_path_test.cc LIBS sa_common)
add_dependencies(cli_unreadable_path_test skillagent)

# `cmake --install` into a fresh prefix; the installed binary's `eval --report` and `run --report`
# from outside the source tree, finding configs/, models/ and the report scripts in the prefix.
# Traced with strace (no file of the source tree opened) except under the sanitizers, whose leak
# checker cannot run under a tracer.
add_test(NAME cli.install_eval_and_run_reports COMMAND sh
  ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
  ${PROJECT_SOURCE_DIR} $<IF:$<OR:$<BOOL:${SA_SANITIZE}>,$<BOOL:${SA_FUZZ}>>,notrace,trace>)
