cmake_minimum_required(VERSION 3.25)
project(skillagents VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SA_OPENMP "Parallelise env stepping and training with OpenMP" ON)
option(SA_SANITIZE "Build with AddressSanitizer and UBSan, every finding fatal" OFF)
option(SA_FUZZ "Build the libFuzzer targets in fuzz/ (needs CMAKE_CXX_COMPILER=clang++)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wno-unused-parameter)
if(SA_SANITIZE)
  # -fno-sanitize-recover=all: a UBSan finding aborts the test instead of printing and going on.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
  add_compile_definitions(SA_SANITIZED_BUILD=1)
endif()
if(SA_FUZZ)
  # Coverage for libFuzzer in every library; the fuzz targets link libFuzzer's main (fuzz/).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
  add_compile_definitions(SA_SANITIZED_BUILD=1)
endif()

find_package(mujoco REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(CLI11 REQUIRED)
find_package(ZLIB REQUIRED)  # CRC-32 of policy files (policies/checksum.cc)
find_package(GTest REQUIRED)
find_package(glfw3 QUIET)
if(SA_OPENMP)
  find_package(OpenMP REQUIRED)
endif()
# MPI is optional: without it `train` and `sweep` run on one process (ppo/dist.h).
option(SA_MPI "Data-parallel training and sweeps over MPI ranks when MPI is found" ON)
if(SA_MPI)
  find_package(MPI COMPONENTS CXX)
endif()

# The version of project() above, the one place it is written: #include "sa_version.h" (SA_VERSION).
configure_file(common/version.h.in ${PROJECT_BINARY_DIR}/generated/sa_version.h @ONLY)
include_directories(${PROJECT_BINARY_DIR}/generated)

# One library target per component folder (docs/architecture.md). Headers are included by their path
# from the repository root, e.g. #include "envs/vec_env.h".
function(sa_library name)
  add_library(${name} ${ARGN})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
endfunction()

function(sa_openmp target)
  if(SA_OPENMP)
    target_link_libraries(${target} PUBLIC OpenMP::OpenMP_CXX)
    target_compile_definitions(${target} PUBLIC SA_HAVE_OPENMP=1)
  endif()
endfunction()

# Component order follows the dependency direction. Every component is required: a missing folder
# is a configure error naming it, never a smaller build.
set(SA_COMPONENTS common physics policies skills envs ppo export robots render executor cli)
foreach(dir IN LISTS SA_COMPONENTS)
  if(NOT EXISTS ${PROJECT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    message(FATAL_ERROR "component ${dir}/ is missing (${PROJECT_SOURCE_DIR}/${dir}/CMakeLists.txt): "
                        "every component in SA_COMPONENTS is required")
  endif()
  add_subdirectory(${dir})
endforeach()

# `cmake --install`: the binary to bin/, and the data `skillagent` reads by default (configs/, the
# MJCF models and committed policies under models/, the Python report scripts) to
# share/skillagents/ in the source tree's layout, so that the configs' relative paths
# (../../models/...) hold there too. common/config.h SourceDir() finds it from the binary.
include(GNUInstallDirs)
set(SA_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/skillagents)
install(TARGETS skillagent RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY configs models DESTINATION ${SA_INSTALL_DATADIR})
# The Python the CLI runs: `eval --report` (report.py), `run --report` (run_report.py),
# `bench policy` / `bench learner` (the PyTorch references).
install(PROGRAMS scripts/report.py scripts/run_report.py scripts/policy_reference.py
                 scripts/learner_reference.py
        DESTINATION ${SA_INSTALL_DATADIR}/scripts)

if(SA_FUZZ)
  add_subdirectory(fuzz)
endif()

enable_testing()
add_subdirectory(tests)
