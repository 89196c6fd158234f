# deal.II-style numbered tests: NAME.cc or NAME.prm with NAME.output
# (NAME.mpirun=2.output runs on two ranks). See doc/testing.md.
include_directories(${CMAKE_CURRENT_SOURCE_DIR})

# A test NAME and its NAME.mpirun=2 variant build the same executable; run
# in parallel (ctest -j), both would compile it at once and one link could
# read a half-written object file. A resource lock per NAME keeps them
# apart; different tests still run in parallel.
function(hfpd_lock_test_variants)
  get_property(_tests DIRECTORY PROPERTY TESTS)
  foreach(_test ${_tests})
    string(REGEX REPLACE "\\.mpirun=[0-9]+" "" _base "${_test}")
    string(REGEX REPLACE "\\.(release|debug)$" "" _base "${_base}")
    set_tests_properties(${_test} PROPERTIES RESOURCE_LOCK "hfpd_${_base}")
  endforeach()
endfunction()
# A test described by a file of lines (tests/overrides/*.args,
# tests/extremes/*.case) takes as many processors as its 'ranks N' line
# says (ctest -j), 1 without one; TIMEOUT as given.
function(hfpd_set_ranks_and_timeout _test _file _timeout)
  file(STRINGS ${_file} _ranks REGEX "^ranks [0-9]+$")
  string(REGEX REPLACE "^ranks " "" _ranks "${_ranks}")
  if(NOT _ranks)
    set(_ranks 1)
  endif()
  set_tests_properties(${_test} PROPERTIES TIMEOUT ${_timeout}
    PROCESSORS ${_ranks})
endfunction()

foreach(_category pd coupling coupled flow parameters scenes examples overrides scripts extremes)
  add_subdirectory(${_category})
endforeach()

# The tree is formatted with its own .clang-format (scripts/check_format.sh
# lists the files that are not; --fix formats them).
find_program(HFPD_CLANG_FORMAT clang-format)
if(HFPD_CLANG_FORMAT)
  add_test(NAME format
    COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/check_format.sh)
else()
  message(WARNING "clang-format not found: the test 'format' is skipped")
endif()
