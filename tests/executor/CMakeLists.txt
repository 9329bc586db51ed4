# One test executable for the executor; every *_test.cc here joins it.
file(GLOB executor_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
if(TARGET sa_executor AND executor_tests)
  sa_test(executor_test ${executor_tests} LIBS sa_executor)
endif()
