# libagent (report §3.1.1): block/ is the shared-memory layout both sides use; core/ has no
# NaoQi dependency; naoqi/ is compiled only with an SDK (-DNAOQI_SDK=<path>), which is not
# available on the project's build machines (see libagent/README.md).
set(NAOQI_SDK "" CACHE PATH "Aldebaran NaoQi 1.x SDK (include/, lib/); empty: no NaoQi glue")
foreach(dir block core naoqi)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
