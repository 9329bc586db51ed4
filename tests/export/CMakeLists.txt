sa_test(export_test export_test.cc corruption_test.cc test_util.cc
        LIBS sa_export sa_policies ${HDF5_C_LIBRARIES})
target_include_directories(export_test PRIVATE ${HDF5_INCLUDE_DIRS})

# The corruption test again under AddressSanitizer + UBSan, always part of the suite (unless the
# whole build is already sanitized: cmake -DSA_SANITIZE=ON). The policy and export sources are
# compiled into the test with the sanitizers; libhdf5 and sa_common stay uninstrumented.
if(NOT SA_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(asan_sources
    ${PROJECT_SOURCE_DIR}/policies/mlp.cc ${PROJECT_SOURCE_DIR}/policies/checksum.cc
    ${PROJECT_SOURCE_DIR}/policies/policy.cc ${PROJECT_SOURCE_DIR}/policies/policy_file.cc
    ${PROJECT_SOURCE_DIR}/export/policy_writer.cc)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/policies/mlp.cc PROPERTIES
    COMPILE_OPTIONS "-ffp-contract=off;-Wno-psabi")
  add_executable(policy_corruption_asan_test corruption_test.cc test_util.cc ${asan_sources})
  target_include_directories(policy_corruption_asan_test PRIVATE ${PROJECT_SOURCE_DIR}
    ${HDF5_INCLUDE_DIRS})
  target_compile_options(policy_corruption_asan_test PRIVATE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(policy_corruption_asan_test PRIVATE -fsanitize=address,undefined)
  target_link_libraries(policy_corruption_asan_test PRIVATE sa_common Eigen3::Eigen
    ${HDF5_C_LIBRARIES} GTest::gtest_main)
  target_compile_definitions(policy_corruption_asan_test PRIVATE
    SA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SA_BINARY_DIR="${PROJECT_BINARY_DIR}" SA_UNDER_ASAN=1)
  gtest_discover_tests(policy_corruption_asan_test TEST_PREFIX "asan." DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp;SA_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

# The command line: bad policy files exit 2; export + bench round trip.
if(TARGET skillagent)
  add_test(NAME cli.policy_missing_file_exits_2 COMMAND sh -c
    "$<TARGET_FILE:skillagent> bench policy --policy /nonexistent/p.h5; test $? -eq 2")
  add_test(NAME cli.policy_not_hdf5_exits_2 COMMAND sh -c
    "$<TARGET_FILE:skillagent> bench policy --policy ${PROJECT_SOURCE_DIR}/docs/policy-format.md; test $? -eq 2")
  add_test(NAME cli.export_random_and_bench_policy COMMAND sh -c
    "set -e; d=$(mktemp -d); $<TARGET_FILE:skillagent> export --random 10,64,64,3 -o $d/p.h5 --json $d/e.json; $<TARGET_FILE:skillagent> bench policy --policy $d/p.h5 --calls 2000 --repeats 1 --json $d/b.json; grep -q '\"allocations_per_call\": 0' $d/b.json; rm -rf $d")
endif()
