sa_test(ppo_test learner_test.cc trainer_test.cc LIBS sa_ppo)
sa_test(ppo_kill_test kill_test.cc LIBS sa_ppo)
sa_test(ppo_schedule_test schedule_test.cc LIBS sa_ppo)
# MPI training and sweeps through the command line (skipped with a message without MPI).
sa_test(ppo_mpi_test mpi_test.cc LIBS sa_ppo)
add_dependencies(ppo_mpi_test skillagent)
