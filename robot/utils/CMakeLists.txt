# Cross-cutting utilities: the clock, llog (§3.2.1), speech (§3.2.3), options (§3.5).
add_library(rs_utils STATIC llog.cpp speech.cpp options.cpp)
target_include_directories(rs_utils PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rs_utils PUBLIC Threads::Threads Boost::program_options PRIVATE flite::flite runswift_warnings)
