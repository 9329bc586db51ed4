# The inference runtime: MLP forward kernel, policy file loader (HDF5). No MuJoCo, no ppo.
sa_library(sa_policies mlp.cc checksum.cc policy.cc policy_file.cc)
target_link_libraries(sa_policies PUBLIC sa_common Eigen3::Eigen PRIVATE ${HDF5_C_LIBRARIES} ZLIB::ZLIB)
target_include_directories(sa_policies PRIVATE ${HDF5_INCLUDE_DIRS})
# mlp.cc: no fused multiply-add, so the SSE2 / AVX2 / AVX-512 paths agree bit for bit (mlp.h);
# -Wno-psabi: the vector types are only passed between always-inline functions.
set_source_files_properties(mlp.cc PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-Wno-psabi")
