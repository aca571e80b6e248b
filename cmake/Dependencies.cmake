# Every dependency is a Debian 12 package; bin/setup installs the ones that are missing
# (the list is in bin/debian-packages.txt).
find_package(Threads REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(GTest REQUIRED)

# flite (speech, report §3.2.3) has no CMake package; Debian ships the headers and libs.
find_path(FLITE_INCLUDE_DIR flite/flite.h REQUIRED)
find_library(FLITE_LIB flite REQUIRED)
find_library(FLITE_VOICE_LIB flite_cmu_us_kal REQUIRED)
find_library(FLITE_LEX_LIB flite_cmulex REQUIRED)
find_library(FLITE_LANG_LIB flite_usenglish REQUIRED)
add_library(flite::flite INTERFACE IMPORTED)
target_include_directories(flite::flite SYSTEM INTERFACE ${FLITE_INCLUDE_DIR})
target_link_libraries(flite::flite INTERFACE
  ${FLITE_VOICE_LIB} ${FLITE_LANG_LIB} ${FLITE_LEX_LIB} ${FLITE_LIB} m)
