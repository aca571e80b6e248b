# runswift_add_subdirectories(): adds every folder beside the calling CMakeLists.txt that has a
# CMakeLists.txt of its own (tests/ and utils/: a folder per subsystem or tool, picked up when
# it is created; re-run cmake then).
function(runswift_add_subdirectories)
  file(GLOB dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
  foreach(dir IN LISTS dirs)
    if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endfunction()
