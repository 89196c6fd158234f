# The tutorial steps as tests: each examples/step-N/step-N runs on its own
# step-N.prm, and its stdout is compared with step-N.output here by numdiff
# with the tolerances of deal.II's test runner (-a 1e-6 -r 1e-8). A
# reference step-N.mpirun=2.output runs the step on two ranks as well. The
# steps come from examples/CMakeLists.txt (HFPD_STEPS): a new step needs
# its reference here, no CMake edit.
find_program(HFPD_NUMDIFF numdiff)
if(NOT HFPD_NUMDIFF)
  message(WARNING "numdiff not found: the tests of the tutorial steps are skipped")
  return()
endif()
foreach(_step ${HFPD_STEPS})
  file(GLOB _references ${CMAKE_CURRENT_SOURCE_DIR}/${_step}.output
    ${CMAKE_CURRENT_SOURCE_DIR}/${_step}.mpirun=*.output)
  if(NOT _references)
    message(WARNING "examples/${_step} has no reference tests/examples/${_step}.output")
  endif()
  foreach(_reference ${_references})
    get_filename_component(_name ${_reference} NAME_WE)
    string(REGEX MATCH "mpirun=([0-9]+)" _mpirun "${_reference}")
    set(_ranks 1)
    set(_test examples/${_step})
    if(_mpirun)
      set(_ranks ${CMAKE_MATCH_1})
      set(_test examples/${_step}.mpirun=${_ranks})
    endif()
    add_test(NAME ${_test}
      COMMAND ${CMAKE_COMMAND}
        -DSTEP=$<TARGET_FILE:${_step}>
        -DPRM=${CMAKE_SOURCE_DIR}/examples/${_step}/${_step}.prm
        -DREFERENCE=${_reference}
        -DRANKS=${_ranks}
        -DMPIEXEC=${DEAL_II_MPIEXEC}
        -DNUMPROC_FLAG=${DEAL_II_MPIEXEC_NUMPROC_FLAG}
        -DNUMDIFF=${HFPD_NUMDIFF}
        -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${_step}.${_ranks}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_step.cmake)
    set_tests_properties(${_test} PROPERTIES PROCESSORS ${_ranks} TIMEOUT 300)
  endforeach()
endforeach()
