# libFuzzer targets for every network parser (issue 8; architecture.md: "every parser has a
# fuzz target"). The project builds with g++, which has no libFuzzer, so each target is compiled
# by clang++ directly from the parser sources when clang++ is installed. ctest runs each for a
# fixed number of executions (LABEL network); a crash, a sanitizer report or a FUZZ_CHECK
# failure fails the test.
find_program(RUNSWIFT_CLANGXX NAMES clang++ clang++-14)
if(NOT RUNSWIFT_CLANGXX)
  message(STATUS "clang++ not found: the libFuzzer targets are not built")
  return()
endif()

set(RUNSWIFT_FUZZ_RUNS 200000 CACHE STRING "Executions per fuzz target in ctest")
# The script target plays a whole game per input, checking the packets after every command;
# half the executions and scripts of at most 1 KiB (~50 lines) keep it to seconds.
math(EXPR fuzz_runs_slow "${RUNSWIFT_FUZZ_RUNS} / 2")

add_executable(make_fuzz_seeds make_fuzz_seeds.cpp)
target_link_libraries(make_fuzz_seeds PRIVATE rs_gc_tools rs_teampacket runswift_warnings)

file(GLOB fuzz_example_scripts ${CMAKE_SOURCE_DIR}/config/gamecontroller/*.gcs)
set(fuzz_seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds)
add_custom_command(
  OUTPUT ${fuzz_seeds}/stamp
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${fuzz_seeds}
  COMMAND make_fuzz_seeds ${fuzz_seeds} ${fuzz_example_scripts}
  COMMAND ${CMAKE_COMMAND} -E touch ${fuzz_seeds}/stamp
  DEPENDS make_fuzz_seeds ${fuzz_example_scripts}
  COMMENT "Fuzz seed corpora")

set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -g -O1 -std=c++20
    -I${CMAKE_SOURCE_DIR}/robot -I${CMAKE_SOURCE_DIR}/utils/gamecontroller
    -I${CMAKE_CURRENT_SOURCE_DIR})
set(robot ${CMAKE_SOURCE_DIR}/robot)
set(tools ${CMAKE_SOURCE_DIR}/utils/gamecontroller)
set(gc_codec ${robot}/gamecontroller/GameControlV7.cpp ${robot}/gamecontroller/GameControlV18.cpp
    ${robot}/gamecontroller/GameInfo.cpp ${robot}/gamecontroller/GameInterpreter.cpp)
# Ninja cannot scan a clang++ invocation outside CMake's compiler model, so every header the
# parsers may include is a dependency.
file(GLOB fuzz_headers ${robot}/gamecontroller/*.hpp ${robot}/transmitter/*.hpp
     ${robot}/receiver/*.hpp ${robot}/types/*.hpp ${robot}/utils/time.hpp ${tools}/*.hpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)

# fuzz_target(<name> <seed subdir> <max len> <runs> <sources...>)
set(fuzz_binaries)
function(fuzz_target name seeds maxlen runs)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${name})
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${RUNSWIFT_CLANGXX} ${fuzz_flags} ${ARGN} -o ${out}
    DEPENDS ${ARGN} ${fuzz_headers}
    COMMENT "libFuzzer target ${name} (clang++)"
    VERBATIM)
  set(fuzz_binaries ${fuzz_binaries} ${out} PARENT_SCOPE)
  add_test(NAME ${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh ${out} ${fuzz_seeds}/${seeds}
                   ${CMAKE_CURRENT_BINARY_DIR}/work/${name} ${runs} ${maxlen})
  set_tests_properties(${name} PROPERTIES LABELS network TIMEOUT 300)
endfunction()

fuzz_target(fuzz_gc_v7 gc_v7 512 ${RUNSWIFT_FUZZ_RUNS}
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_gc_v7.cpp ${gc_codec})
fuzz_target(fuzz_gc_v18 gc_v18 512 ${RUNSWIFT_FUZZ_RUNS}
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_gc_v18.cpp ${gc_codec})
fuzz_target(fuzz_team_packet team_packet 2048 ${RUNSWIFT_FUZZ_RUNS}
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_team_packet.cpp ${robot}/transmitter/TeamPacket.cpp
  ${robot}/receiver/TeammateTracker.cpp ${robot}/types/ActionCommand.cpp)
fuzz_target(fuzz_pcap pcap 4096 ${RUNSWIFT_FUZZ_RUNS}
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_pcap.cpp ${tools}/Pcap.cpp)
fuzz_target(fuzz_game_script game_script 1024 ${fuzz_runs_slow}
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_game_script.cpp ${tools}/GameScript.cpp ${tools}/GameModel.cpp
  ${tools}/GcJson.cpp ${gc_codec})
# Issue 18: the recording reader and the Off-Nao message parser. Their seeds come from their own
# generator (runswift's record and message encoders), beside the ones above.
add_executable(make_recording_fuzz_seeds make_recording_fuzz_seeds.cpp)
target_link_libraries(make_recording_fuzz_seeds PRIVATE rs_offnao_protocol rs_recording runswift_warnings)
set(recording_seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds_recording)
add_custom_command(
  OUTPUT ${recording_seeds}/stamp
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${recording_seeds}
  COMMAND make_recording_fuzz_seeds ${recording_seeds}
  COMMAND ${CMAKE_COMMAND} -E touch ${recording_seeds}/stamp
  DEPENDS make_recording_fuzz_seeds
  COMMENT "Fuzz seed corpora (recording, Off-Nao)")
file(GLOB_RECURSE recording_fuzz_headers ${robot}/*.hpp)
list(APPEND fuzz_headers ${recording_fuzz_headers})
math(EXPR fuzz_runs_quarter "${RUNSWIFT_FUZZ_RUNS} / 4")
# A recording record is CBOR of up to 16 KiB here (a perception record is ~3.5 KiB): ~5000 a second.
fuzz_target(fuzz_recording ../seeds_recording/recording 16384 ${fuzz_runs_quarter}
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_recording.cpp ${robot}/recording/RecordCodec.cpp
  ${robot}/recording/RecordingFile.cpp)
fuzz_target(fuzz_offnao_message ../seeds_recording/offnao 8192 ${fuzz_runs_slow}
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_offnao_message.cpp ${robot}/transmitter/OffNaoProtocol.cpp
  ${robot}/recording/RecordingFile.cpp)

# The harness must fail on a sanitizer report; this target has one on purpose. Its test passes
# only if the report is there and run_fuzz.sh exited non-zero.
set(out ${CMAKE_CURRENT_BINARY_DIR}/fuzz_selfcheck)
add_custom_command(
  OUTPUT ${out}
  COMMAND ${RUNSWIFT_CLANGXX} ${fuzz_flags} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_selfcheck.cpp -o ${out}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_selfcheck.cpp
  COMMENT "libFuzzer target fuzz_selfcheck (clang++)"
  VERBATIM)
list(APPEND fuzz_binaries ${out})
add_test(NAME fuzz_selfcheck
         COMMAND sh -c "\"$0\" \"$@\"; echo \"run_fuzz.sh exit=$?\""
                 ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh ${out} ${fuzz_seeds}/selfcheck
                 ${CMAKE_CURRENT_BINARY_DIR}/work/fuzz_selfcheck 1000 64)
set_tests_properties(fuzz_selfcheck PROPERTIES LABELS network TIMEOUT 120
  PASS_REGULAR_EXPRESSION "ERROR: AddressSanitizer: heap-buffer-overflow"
  FAIL_REGULAR_EXPRESSION "run_fuzz.sh exit=0")

add_custom_target(runswift_fuzzers ALL DEPENDS ${fuzz_binaries} ${fuzz_seeds}/stamp ${recording_seeds}/stamp)
