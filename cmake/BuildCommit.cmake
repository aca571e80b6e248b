# cmake -P script run at every build by the rs_build_commit target (cmake/BuildInfo.cmake):
# writes OUTPUT from TEMPLATE with the checkout's commit and whether it is dirty. Outside a git
# checkout (a source tarball) the commit is "unknown".
find_package(Git QUIET)
set(RUNSWIFT_GIT_COMMIT "unknown")
set(RUNSWIFT_GIT_DIRTY 0)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} rev-parse HEAD
                  OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE rc ERROR_QUIET)
  if(rc EQUAL 0 AND commit)
    set(RUNSWIFT_GIT_COMMIT "${commit}")
    # Dirty: tracked files differ from HEAD (staged or not). Untracked files are not counted:
    # build folders and editors' files would make every tree dirty.
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} status --porcelain --untracked-files=no
                    OUTPUT_VARIABLE status RESULT_VARIABLE rc ERROR_QUIET)
    if(NOT rc EQUAL 0 OR status)
      set(RUNSWIFT_GIT_DIRTY 1)
    endif()
  endif()
endif()
if(RUNSWIFT_GIT_DIRTY)
  set(RUNSWIFT_GIT_STATE "dirty")
else()
  set(RUNSWIFT_GIT_STATE "clean")
endif()
configure_file(${TEMPLATE} ${OUTPUT} @ONLY)
