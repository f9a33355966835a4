# Google Benchmark programs, one folder per stage (bench/<stage>/).
foreach(stage core datagen models train tables planner evaluate perception pipeline)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
