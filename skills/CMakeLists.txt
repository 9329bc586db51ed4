# The skill-agent library (paper section 3): contact states, d-state rules, every skill's reward
# and termination. Depends only on sa_common: no MuJoCo.
sa_library(sa_skills taxonomy.cc reward.cc notation.cc)
target_link_libraries(sa_skills PUBLIC sa_common)
