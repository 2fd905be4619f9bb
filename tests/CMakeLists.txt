# Unit and validation tests, one folder per library; each folder adds its own ctest entries.
include(GoogleTest)
foreach(dir core mesh io dem fem coupling postProcessing applications tutorials fuzz reliability)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
