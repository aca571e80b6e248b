// The two Boost.Program_options classes a subsystem's options header names (its addXOptions
// takes an options_description, its xConfig reads a variables_map), declared without
// <boost/program_options.hpp>, so the headers that every module includes stay light. One copy
// for runswift's config headers; libagent has its own (core/ProgramOptionsFwd.hpp), as it may
// include nothing of runswift's utils (issue 12).
#pragma once

namespace boost::program_options {
class options_description;
class variables_map;
}  // namespace boost::program_options
