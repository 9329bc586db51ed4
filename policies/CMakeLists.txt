sa_library(sa_policies mlp.cc)
target_link_libraries(sa_policies PUBLIC sa_common Eigen3::Eigen)
