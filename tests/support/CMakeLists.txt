# The one allocation counter (alloc_counter.h): a static library for test binaries, and the same
# source as a shared library that `skillagent bench policy` is run under with LD_PRELOAD.
add_library(sa_alloc_counter STATIC alloc_counter.cc)
target_include_directories(sa_alloc_counter PUBLIC ${PROJECT_SOURCE_DIR})
add_library(sa_alloc_counter_preload SHARED alloc_counter.cc)
target_include_directories(sa_alloc_counter_preload PRIVATE ${PROJECT_SOURCE_DIR})

# The counter itself: every allocation function and operator new is seen.
sa_test(alloc_counter_test alloc_counter_test.cc LIBS sa_alloc_counter)
if(SA_FUZZ)
  # Preloaded into uninstrumented programs too (timeout, sh): no libFuzzer coverage hooks, whose
  # runtime (__sancov_*) only the fuzz targets link.
  target_compile_options(sa_alloc_counter_preload PRIVATE -fno-sanitize=fuzzer-no-link)
endif()
