# One test per fuzz finding (docs/reliability.md, "Findings so far"): the finding's input, kept in
# fuzz/corpus/<target>/regression_*, through the loader its fuzz target calls, in the plain suite
# (no libFuzzer, no clang). Under `scripts/test.sh --sanitize` the same tests run with ASan + UBSan,
# which is what catches a finding whose only symptom is undefined behaviour (the empty record).
sa_test(fuzz_regressions_test fuzz_regressions_test.cc LIBS sa_envs sa_ppo sa_policies)
