# Run one tutorial step on its .prm and compare its stdout with the
# reference (cmake -P; the variables come from tests/examples/CMakeLists.txt).
file(MAKE_DIRECTORY ${WORK})
if(RANKS GREATER 1)
  set(_command ${MPIEXEC} ${NUMPROC_FLAG} ${RANKS} ${STEP} ${PRM})
else()
  set(_command ${STEP} ${PRM})
endif()
execute_process(COMMAND ${_command}
  WORKING_DIRECTORY ${WORK}
  OUTPUT_FILE ${WORK}/output
  ERROR_VARIABLE _errors
  RESULT_VARIABLE _result)
if(NOT _result EQUAL 0)
  message(FATAL_ERROR "${STEP} ${PRM} failed (${_result}):\n${_errors}")
endif()
include(${CMAKE_CURRENT_LIST_DIR}/../compare_output.cmake)
