# The skill-agent library (paper section 3): contact states, d-state rules, every skill's reward
# and termination, and the skill agent (agent.h). Depends only on sa_common and Eigen (header-only):
# no MuJoCo.
sa_library(sa_skills taxonomy.cc reward.cc notation.cc agent.cc frames.cc)
target_link_libraries(sa_skills PUBLIC sa_common Eigen3::Eigen)
