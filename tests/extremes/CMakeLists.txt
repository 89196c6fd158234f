# The extremes matrix (doc/stability.md): one input at a time pushed to its
# edge on the small scenes of Ex. 1, 2, 3 and 5. Each NAME.case names the
# scene, the overrides, what must happen (run, stop or refuse) and what must
# hold (bounds on the results); run_extreme.py runs it, checks that no CSV
# holds NaN or inf, prints the summary and compares it with NAME.output. A
# new case needs no CMake edit.
# HFPD_PYTHON3 and HFPD_NUMDIFF: found (and cached) by tests/scripts and
# tests/overrides.
if(NOT HFPD_PYTHON3 OR NOT HFPD_NUMDIFF)
  message(WARNING "python3 or numdiff not found: the extremes tests are skipped")
  return()
endif()
file(GLOB _cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.case)
foreach(_case ${_cases})
  get_filename_component(_name ${_case} NAME_WE)
  add_test(NAME extremes/${_name}
    COMMAND ${HFPD_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/run_extreme.py
      --hfpd $<TARGET_FILE:hfpd> --case ${_case} --source ${CMAKE_SOURCE_DIR}
      --work ${CMAKE_CURRENT_BINARY_DIR}/${_name}
      --reference ${CMAKE_CURRENT_SOURCE_DIR}/${_name}.output
      --numdiff ${HFPD_NUMDIFF} --mpiexec ${DEAL_II_MPIEXEC})
  # A case that hangs or loops without progress fails at the timeout.
  hfpd_set_ranks_and_timeout(extremes/${_name} ${_case} 180)
endforeach()
