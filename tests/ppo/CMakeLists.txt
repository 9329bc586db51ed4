sa_test(ppo_test learner_test.cc trainer_test.cc LIBS sa_ppo)
