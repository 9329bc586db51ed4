# libFuzzer targets for every loader of outside input (docs/reliability.md), built in the
# sanitized suite's folder (scripts/configure_sanitized.sh build-asan, then
# cmake --build build-asan --target fuzz_all). The root CMakeLists.txt instruments the whole
# project (coverage + ASan + UBSan) when SA_FUZZ is on; the targets add libFuzzer's main.
# scripts/fuzz.sh builds and runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SA_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

add_custom_target(fuzz_all)
function(sa_fuzz_target name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_definitions(${name} PRIVATE SA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz_all ${name})
endfunction()

sa_fuzz_target(fuzz_env_config sa_envs)
sa_fuzz_target(fuzz_train_config sa_ppo)
sa_fuzz_target(fuzz_robot_config sa_robots)
sa_fuzz_target(fuzz_task_model sa_executor)
sa_fuzz_target(fuzz_notation sa_skills)
sa_fuzz_target(fuzz_policy_file sa_policies)
sa_fuzz_target(fuzz_checkpoint sa_ppo sa_policies)
target_link_libraries(fuzz_robot_config PRIVATE ${CMAKE_DL_LIBS})
