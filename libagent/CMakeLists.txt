# libagent (report §3.1.1): core/ has no NaoQi dependency; naoqi/ is compiled only with an SDK.
foreach(dir core naoqi)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
