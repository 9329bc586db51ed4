# The one allocation counter (alloc_counter.h): a static library for test binaries, and the same
# source as a shared library that `skillagent bench policy` is run under with LD_PRELOAD.
add_library(sa_alloc_counter STATIC alloc_counter.cc)
target_include_directories(sa_alloc_counter PUBLIC ${PROJECT_SOURCE_DIR})
add_library(sa_alloc_counter_preload SHARED alloc_counter.cc)
target_include_directories(sa_alloc_counter_preload PRIVATE ${PROJECT_SOURCE_DIR})

# The counter itself: every allocation function and operator new is seen.
sa_test(alloc_counter_test alloc_counter_test.cc LIBS sa_alloc_counter)
