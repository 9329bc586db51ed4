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
    ${HDF5_C_LIBRARIES} ZLIB::ZLIB GTest::gtest_main)
  target_compile_definitions(policy_corruption_asan_test PRIVATE
    SA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SA_BINARY_DIR="${PROJECT_BINARY_DIR}" SA_UNDER_ASAN=1)
  gtest_discover_tests(policy_corruption_asan_test TEST_PREFIX "asan." DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp;SA_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

# The command line: bad policy files exit 2; export + bench round trip.
add_test(NAME cli.version_is_the_projects COMMAND sh -c
  "$<TARGET_FILE:skillagent> --version | grep -qx 'skillagent ${PROJECT_VERSION}'")
add_test(NAME cli.policy_missing_file_exits_2 COMMAND sh -c
  "$<TARGET_FILE:skillagent> bench policy --policy /nonexistent/p.h5; test $? -eq 2")
add_test(NAME cli.policy_not_hdf5_exits_2 COMMAND sh -c
  "$<TARGET_FILE:skillagent> bench policy --policy ${PROJECT_SOURCE_DIR}/docs/policy-format.md; test $? -eq 2")
# Allocations counted by the preloaded counter (the shipped binary has none): exactly 0.
add_test(NAME cli.export_random_and_bench_policy COMMAND sh -c
  "set -e; d=$(mktemp -d); $<TARGET_FILE:skillagent> export --random 10,64,64,3 -o $d/p.h5 --json $d/e.json; LD_PRELOAD=$<TARGET_FILE:sa_alloc_counter_preload> $<TARGET_FILE:skillagent> bench policy --policy $d/p.h5 --calls 2000 --repeats 1 --json $d/b.json; python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); print(j[\"allocations\"], \"allocations in\", j[\"allocation_calls\"], \"calls\"); sys.exit(0 if j[\"allocations\"] == 0 and j[\"allocation_calls\"] >= 10000 else 1)' $d/b.json; rm -rf $d")
# Without the counter the benchmark says so instead of claiming 0.
add_test(NAME cli.bench_policy_without_counter_reports_null COMMAND sh -c
  "set -e; d=$(mktemp -d); $<TARGET_FILE:skillagent> export --random 4,8,2 -o $d/p.h5; $<TARGET_FILE:skillagent> bench policy --policy $d/p.h5 --calls 200 --repeats 1 --json $d/b.json; python3 -c 'import json,sys; sys.exit(0 if json.load(open(sys.argv[1]))[\"allocations\"] is None else 1)' $d/b.json; rm -rf $d")
if(SA_SANITIZE)
  # AddressSanitizer checks that its runtime is the first library; the preloaded counter is
  # built with it (it counts through ASan's allocator hook) and may come first.
  set_tests_properties(cli.export_random_and_bench_policy PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=verify_asan_link_order=0")
endif()
