sa_test(skills_test taxonomy_test.cc reward_test.cc notation_test.cc paper_test.cc LIBS sa_skills)
sa_test(skills_agent_test agent_test.cc ${PROJECT_SOURCE_DIR}/tests/policies/alloc_counter.cc
        LIBS sa_skills)
