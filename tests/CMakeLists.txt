# deal.II-style numbered tests: NAME.cc or NAME.prm with NAME.output
# (NAME.mpirun=2.output runs on two ranks). See doc/testing.md.
include_directories(${CMAKE_CURRENT_SOURCE_DIR})
foreach(_category pd coupling coupled flow parameters scenes)
  add_subdirectory(${_category})
endforeach()
