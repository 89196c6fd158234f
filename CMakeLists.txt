## hfpd: hybrid FEM/peridynamics hydraulic fracture (Ni et al., CMAME 2020)
cmake_minimum_required(VERSION 3.13.4)

find_package(deal.II 9.4 QUIET
  HINTS ${deal.II_DIR} ${DEAL_II_DIR} ../ ../../ $ENV{DEAL_II_DIR})
if(NOT ${deal.II_FOUND})
  message(FATAL_ERROR "\n*** hfpd needs deal.II 9.4 or newer, which was not found. ***\n"
    "On Debian 12: apt-get install libdeal.ii-dev numdiff\n"
    "or pass -DDEAL_II_DIR=/path/to/deal.II to cmake.\n")
endif()

# hfpd is a distributed code: refuse a deal.II built without what it needs.
foreach(_feature MPI P4EST TRILINOS)
  if(NOT DEAL_II_WITH_${_feature})
    message(FATAL_ERROR "\n*** hfpd needs deal.II configured with ${_feature} "
      "(DEAL_II_WITH_${_feature} is OFF in ${deal.II_DIR}). ***\n"
      "Debian's libdeal.ii-dev has it; a custom build needs -DDEAL_II_WITH_${_feature}=ON.\n")
  endif()
endforeach()

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE "Release" CACHE STRING "Release or Debug" FORCE)
endif()
if(NOT CMAKE_BUILD_TYPE MATCHES "^(Release|Debug)$")
  message(FATAL_ERROR "CMAKE_BUILD_TYPE must be Release or Debug, not '${CMAKE_BUILD_TYPE}'")
endif()

deal_ii_initialize_cached_variables()
project(hfpd CXX)

file(GLOB_RECURSE HFPD_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/source/*.cc)
list(REMOVE_ITEM HFPD_LIB_SOURCES ${CMAKE_SOURCE_DIR}/source/main.cc)

# MUMPS' C interface (SparseDirectMumps: the symmetric LDL^T of the
# consolidation system). Debian: libmumps-dev, which deal.II's Trilinos and
# PETSc already depend on.
find_path(HFPD_MUMPS_INCLUDE dmumps_c.h)
find_library(HFPD_DMUMPS dmumps)
if(NOT HFPD_MUMPS_INCLUDE OR NOT HFPD_DMUMPS)
  message(FATAL_ERROR "\n*** hfpd needs MUMPS (dmumps_c.h and libdmumps), not found. ***\n"
    "On Debian 12: apt-get install libmumps-dev\n")
endif()

# The PD bond loops (osb_bond_kernels.cc, free of deal.II's headers) for the
# building machine's vector instructions (AVX2, AVX-512): off by default, so
# that a build runs on any x86-64; the loops give the same bits either way
# (no fused multiply-add in that file, on or off).
option(HFPD_NATIVE_ARCH "Compile the PD bond loops with -march=native" OFF)
set(_kernel_options -ffp-contract=off)
if(HFPD_NATIVE_ARCH)
  list(APPEND _kernel_options -march=native)
endif()
set_source_files_properties(${CMAKE_SOURCE_DIR}/source/peridynamics/osb_bond_kernels.cc
  PROPERTIES COMPILE_OPTIONS "${_kernel_options}")

add_library(hfpd_lib SHARED ${HFPD_LIB_SOURCES})
target_include_directories(hfpd_lib PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_include_directories(hfpd_lib SYSTEM PUBLIC ${HFPD_MUMPS_INCLUDE})
target_link_libraries(hfpd_lib ${HFPD_DMUMPS})
deal_ii_setup_target(hfpd_lib)

add_executable(hfpd ${CMAKE_SOURCE_DIR}/source/main.cc)
target_link_libraries(hfpd hfpd_lib)
deal_ii_setup_target(hfpd)

# The tutorial steps (examples/step-N/), each a program on hfpd_lib.
add_subdirectory(examples)

enable_testing()
add_subdirectory(tests)
add_subdirectory(benchmarks)
