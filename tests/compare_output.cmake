# Included by the test scripts that run a program themselves (cmake -P):
# compare ${WORK}/output with ${REFERENCE} as deal.II's test runner does
# (numdiff -a 1e-6 -r 1e-8), and fail with the differences.
execute_process(COMMAND ${NUMDIFF} -q -a 1e-6 -r 1e-8
  -s " \t\n=,:;<>[](){}^" ${WORK}/output ${REFERENCE}
  RESULT_VARIABLE _result)
if(NOT _result EQUAL 0)
  execute_process(COMMAND ${NUMDIFF} -a 1e-6 -r 1e-8
    -s " \t\n=,:;<>[](){}^" ${WORK}/output ${REFERENCE}
    OUTPUT_VARIABLE _diff)
  message(FATAL_ERROR "${WORK}/output differs from ${REFERENCE}:\n${_diff}")
endif()
