sa_test(ppo_test learner_test.cc trainer_test.cc LIBS sa_ppo)
sa_test(ppo_kill_test kill_test.cc LIBS sa_ppo)
sa_test(ppo_schedule_test schedule_test.cc LIBS sa_ppo)
