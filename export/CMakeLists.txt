# Writes policy files (docs/policy-format.md) from PolicyData, and from trainer checkpoints.
sa_library(sa_export policy_writer.cc from_checkpoint.cc)
target_link_libraries(sa_export PUBLIC sa_ppo sa_policies sa_common PRIVATE ${HDF5_C_LIBRARIES})
target_include_directories(sa_export PRIVATE ${HDF5_INCLUDE_DIRS})
