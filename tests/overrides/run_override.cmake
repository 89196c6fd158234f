# Run hfpd on a scene with the --set overrides of one NAME.args file and
# check the result (cmake -P; the variables come from CMakeLists.txt here).
# NAME.args: lines 'scene PATH' (relative to the source tree), 'set
# OVERRIDE' (one per --set, in order), 'exit CODE' and optionally 'ranks N'
# (run by mpirun), 'option WORD' (a further argument, such as --resume) and
# 'filter REGEX' (what matches is replaced by
# <filtered> before the comparison: a number that belongs to the machine,
# not to the scene); '#' starts a comment.
cmake_policy(SET CMP0057 NEW) # if(IN_LIST)
file(STRINGS ${ARGUMENTS} _lines)
set(_command ${HFPD})
set(_overridden_paths)
set(_expected_exit 0)
set(_ranks 1)
set(_filters)
foreach(_line ${_lines})
  if(_line MATCHES "^scene (.*)$")
    list(INSERT _command 1 ${SOURCE_DIR}/${CMAKE_MATCH_1})
  elseif(_line MATCHES "^set (.*)$")
    list(APPEND _command --set "${CMAKE_MATCH_1}")
    # The entry's path: before the first '=', without blanks around '/'.
    string(REGEX REPLACE "=.*$" "" _path "${CMAKE_MATCH_1}")
    string(REGEX REPLACE " */ *" "/" _path "${_path}")
    string(STRIP "${_path}" _path)
    list(APPEND _overridden_paths "${_path}")
  elseif(_line MATCHES "^exit ([0-9]+)$")
    set(_expected_exit ${CMAKE_MATCH_1})
  elseif(_line MATCHES "^ranks ([0-9]+)$")
    set(_ranks ${CMAKE_MATCH_1})
  elseif(_line MATCHES "^filter (.*)$")
    list(APPEND _filters "${CMAKE_MATCH_1}")
  elseif(_line MATCHES "^option (.*)$")
    list(APPEND _command "${CMAKE_MATCH_1}")
  endif()
endforeach()
if(_ranks GREATER 1)
  list(INSERT _command 0 ${MPIEXEC} ${NUMPROC_FLAG} ${_ranks})
endif()

# A fresh folder, so that whatever is in it afterwards this run wrote.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${_command}
  WORKING_DIRECTORY ${WORK}
  OUTPUT_VARIABLE _stdout
  ERROR_VARIABLE _stderr
  RESULT_VARIABLE _result)
if(NOT _result EQUAL _expected_exit)
  message(FATAL_ERROR "exit code ${_result}, expected ${_expected_exit}:\n"
    "${_stdout}\n${_stderr}")
endif()

if(_expected_exit EQUAL 0)
  # The run's summary, then each overridden entry as used_parameters.prm
  # recorded it: the override reached the file, not only the run.
  set(_output "${_stdout}")
  file(GLOB_RECURSE _used ${WORK}/*used_parameters.prm)
  if(NOT _used)
    message(FATAL_ERROR "the run wrote no used_parameters.prm")
  endif()
  # Walk its lines with the path of subsections they are in. ';', '[' and
  # ']' are replaced first: a CMake list would split and join lines there.
  file(READ ${_used} _used_text)
  string(REPLACE ";" "<semicolon>" _used_text "${_used_text}")
  string(REPLACE "[" "<open>" _used_text "${_used_text}")
  string(REPLACE "]" "<close>" _used_text "${_used_text}")
  string(REPLACE "\n" ";" _used_lines "${_used_text}")
  set(_subsections "")
  set(_found "")
  foreach(_used_line IN LISTS _used_lines)
    string(REGEX REPLACE "#.*$" "" _used_line "${_used_line}")
    string(STRIP "${_used_line}" _used_line)
    if(_used_line MATCHES "^subsection (.*)$")
      string(APPEND _subsections "${CMAKE_MATCH_1}/")
    elseif(_used_line STREQUAL "end")
      string(REGEX REPLACE "[^/]*/$" "" _subsections "${_subsections}")
    elseif(_used_line MATCHES "^set ([^=]*[^ =]) *= *(.*)$")
      set(_path "${_subsections}${CMAKE_MATCH_1}")
      if("${_path}" IN_LIST _overridden_paths)
        string(APPEND _found "used_parameters.prm: ${_path} = ${CMAKE_MATCH_2}\n")
      endif()
    endif()
  endforeach()
  string(APPEND _output "${_found}")
else()
  # hfpd's message (not what mpirun adds around it), and that the run
  # stopped before writing anything.
  string(REPLACE ";" "<semicolon>" _messages "${_stderr}")
  string(REGEX MATCHALL "hfpd:[^\n]*\n" _messages "${_messages}")
  string(REPLACE ";" "" _messages "${_messages}")
  string(REPLACE "<semicolon>" ";" _messages "${_messages}")
  file(GLOB_RECURSE _written LIST_DIRECTORIES true ${WORK}/*)
  list(LENGTH _written _count)
  set(_output "${_messages}files written: ${_count}\n")
endif()
# The messages name files by their path in the source tree.
string(REPLACE "${SOURCE_DIR}/" "" _output "${_output}")
foreach(_filter ${_filters})
  string(REGEX REPLACE "${_filter}" "<filtered>" _output "${_output}")
endforeach()
file(WRITE ${WORK}/output "${_output}")

include(${CMAKE_CURRENT_LIST_DIR}/../compare_output.cmake)
