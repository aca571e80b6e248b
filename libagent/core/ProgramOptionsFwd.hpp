// The two Boost.Program_options classes libagent's option headers name (AgentConfig,
// SystemCommandRunner), declared without <boost/program_options.hpp>. runswift's config headers
// share robot/utils/ProgramOptionsFwd.hpp; libagent has this copy as it includes nothing of
// runswift's utils (issue 12's layering).
#pragma once

namespace boost::program_options {
class options_description;
class variables_map;
}  // namespace boost::program_options
