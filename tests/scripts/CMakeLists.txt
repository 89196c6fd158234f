# The Python scripts under scripts/ that the docs' tables come from, run on
# small scenes (each test is a Python program here that exits nonzero when
# a check fails). Debian's python3: the system one has its matplotlib.
find_program(HFPD_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT HFPD_PYTHON3)
  find_program(HFPD_PYTHON3 python3)
endif()
if(NOT HFPD_PYTHON3)
  message(WARNING "python3 not found: the tests of scripts/ are skipped")
  return()
endif()
add_test(NAME scripts/study_driver
  COMMAND ${HFPD_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/study_driver.py
    ${CMAKE_SOURCE_DIR} $<TARGET_FILE:hfpd>
    ${CMAKE_CURRENT_BINARY_DIR}/study_driver)
set_tests_properties(scripts/study_driver PROPERTIES TIMEOUT 300)

# SIGTERM and SIGINT: a run ends after its current step with exit code 5,
# its summary and whole CSV rows (1 and 2 ranks).
add_test(NAME scripts/stop_signal
  COMMAND ${HFPD_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/stop_signal.py
    ${CMAKE_SOURCE_DIR} $<TARGET_FILE:hfpd>
    ${CMAKE_CURRENT_BINARY_DIR}/stop_signal ${DEAL_II_MPIEXEC})
set_tests_properties(scripts/stop_signal PROPERTIES TIMEOUT 300 PROCESSORS 2)

# Checkpoint and resume: every scene kind killed and resumed repeats its
# uninterrupted run (bitwise where that run repeats itself), a checkpoint
# resumes on another rank count, a changed scene is refused.
add_test(NAME scripts/restart
  COMMAND ${HFPD_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/restart.py
    ${CMAKE_SOURCE_DIR} $<TARGET_FILE:hfpd>
    ${CMAKE_CURRENT_BINARY_DIR}/restart ${DEAL_II_MPIEXEC})
set_tests_properties(scripts/restart PROPERTIES TIMEOUT 900 PROCESSORS 2)

# 20 SIGKILLs at random moments, on 1 and on 2 ranks: the CSV files stay
# whole and the run always resumes to the uninterrupted result.
add_test(NAME scripts/restart_kill_loop
  COMMAND ${HFPD_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/restart_kill_loop.py
    ${CMAKE_SOURCE_DIR} $<TARGET_FILE:hfpd>
    ${CMAKE_CURRENT_BINARY_DIR}/restart_kill_loop ${DEAL_II_MPIEXEC})
set_tests_properties(scripts/restart_kill_loop PROPERTIES TIMEOUT 600
  PROCESSORS 2)

# The VTU reader against the scene's own printed opening (1 and 2 ranks),
# and the 3D picture script.
add_test(NAME scripts/vtu_pictures
  COMMAND ${HFPD_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/vtu_pictures.py
    ${CMAKE_SOURCE_DIR} $<TARGET_FILE:hfpd>
    ${CMAKE_CURRENT_BINARY_DIR}/vtu_pictures ${DEAL_II_MPIEXEC})
set_tests_properties(scripts/vtu_pictures PROPERTIES TIMEOUT 300 PROCESSORS 2)
