sa_test(skills_test taxonomy_test.cc reward_test.cc notation_test.cc paper_test.cc LIBS sa_skills)
