# Command-line overrides (hfpd SCENE.prm --set "A/B/Entry = value"). The
# runner of deal.II's .prm tests passes hfpd nothing but the file, so each
# test here is NAME.args (the scene, the overrides, the exit code expected)
# with its reference NAME.output, run by run_override.cmake: a run that
# should succeed compares its stdout and the overridden lines of its
# used_parameters.prm; one that should fail compares its message and checks
# that it wrote nothing. A new test needs no CMake edit.
find_program(HFPD_NUMDIFF numdiff)
if(NOT HFPD_NUMDIFF)
  message(WARNING "numdiff not found: the tests of --set are skipped")
  return()
endif()
file(GLOB _arguments CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.args)
foreach(_argument_file ${_arguments})
  get_filename_component(_name ${_argument_file} NAME_WE)
  add_test(NAME overrides/${_name}
    COMMAND ${CMAKE_COMMAND}
      -DHFPD=$<TARGET_FILE:hfpd>
      -DARGUMENTS=${_argument_file}
      -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
      -DREFERENCE=${CMAKE_CURRENT_SOURCE_DIR}/${_name}.output
      -DNUMDIFF=${HFPD_NUMDIFF}
      -DMPIEXEC=${DEAL_II_MPIEXEC}
      -DNUMPROC_FLAG=${DEAL_II_MPIEXEC_NUMPROC_FLAG}
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${_name}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_override.cmake)
  hfpd_set_ranks_and_timeout(overrides/${_name} ${_argument_file} 120)
endforeach()
