# The thread watcher (§3.1.2).
add_library(rs_thread STATIC ThreadWatcher.cpp)
target_include_directories(rs_thread PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rs_thread PUBLIC rs_utils Threads::Threads PRIVATE runswift_warnings)
