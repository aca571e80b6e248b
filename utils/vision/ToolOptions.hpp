// The command-line options the vision tools share, in one wording and one type, for
// options::parseToolCommandLine (issue 12: one command-line parser for every tool).
#pragma once

#include <boost/program_options.hpp>

namespace vision::tools {

// --help, --frames DIR and, with `table`, --table FILE.ctable (both required).
inline void addFrameOptions(boost::program_options::options_description& desc, bool table = true) {
  namespace po = boost::program_options;
  desc.add_options()("help,h", "this help")
      ("frames", po::value<std::string>()->required(), "folder of recorded frames (meta.json)");
  if (table) desc.add_options()("table", po::value<std::string>()->required(), "colour table (.ctable)");
}

}  // namespace vision::tools
