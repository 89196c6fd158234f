# The tutorial steps: every folder examples/step-N/ with a step-N.cc is one
# program, built against hfpd_lib (a new step needs no edit here).
# tests/examples/ runs each on its own step-N.prm.
file(GLOB _hfpd_step_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/step-*)
set(HFPD_STEPS "" CACHE INTERNAL "the tutorial steps")
foreach(_dir ${_hfpd_step_dirs})
  get_filename_component(_step ${_dir} NAME)
  if(IS_DIRECTORY ${_dir} AND EXISTS ${_dir}/${_step}.cc)
    add_executable(${_step} ${_dir}/${_step}.cc)
    target_link_libraries(${_step} hfpd_lib)
    deal_ii_setup_target(${_step})
    # build/examples/step-N/step-N, beside a copy of its .prm, so that
    # "cd build/examples/step-N && ./step-N" runs it as deal.II's steps run.
    set_target_properties(${_step} PROPERTIES
      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${_step})
    configure_file(${_dir}/${_step}.prm
      ${CMAKE_CURRENT_BINARY_DIR}/${_step}/${_step}.prm COPYONLY)
    list(APPEND _steps ${_step})
  endif()
endforeach()
set(HFPD_STEPS "${_steps}" CACHE INTERNAL "the tutorial steps")
