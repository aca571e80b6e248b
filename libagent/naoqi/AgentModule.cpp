// NOT COMPILED HERE (no NaoQi SDK): see NaoqiDcm.hpp.
#include "naoqi/AgentModule.hpp"

#include <boost/bind.hpp>
#include <boost/program_options.hpp>
#include <fstream>
#include <stdexcept>

#include "utils/llog.hpp"
#include "utils/speech.hpp"
#include "utils/ReadFile.hpp"

namespace po = boost::program_options;

namespace libagent {

namespace {
const char* kConfigFile = "/home/nao/data/libagent.cfg";
}

AgentModule::AgentModule(boost::shared_ptr<AL::ALBroker> broker, const std::string& name)
    : AL::ALModule(broker, name) {
  setModuleDescription("runswift's bridge to the DCM: shared memory, safety sit, buttons, LEDs");

  po::options_description desc("libagent");
  addAgentOptions(desc);
  addSystemCommandOptions(desc);
  po::variables_map vm;
  // A regular file of bounded size, or absent (issue 20: no reader takes /dev/zero).
  if (const auto text = rsfile::readFileIfExists(kConfigFile, rsfile::kConfigMaxBytes, "libagent config")) {
    std::istringstream file(*text);
    po::store(po::parse_config_file(file, desc), vm);
  }
  po::notify(vm);
  config_ = agentConfig(vm);

  speech::Config sc;
  sc.output = speech::Output::Speaker;
  speech::configure(sc);
  speaker_ = [](std::string_view text) { speech::say(text); };
  logger_ = [](LogLevel level, std::string_view line) {
    switch (level) {
      case LogLevel::Error: llog(ERROR) << line; break;
      case LogLevel::Warning: llog(WARNING) << line; break;
      case LogLevel::Info: llog(INFO) << line; break;
    }
  };

  dcm_.reset(new NaoqiDcm(broker));
  runner_.reset(new SystemCommandRunner(systemCommandConfig(vm)));

  entry_ = libagent_entry_points(kEntryVersion);
  char error[512] = {};
  CreateArgs args;
  args.dcm = dcm_.get();
  args.runner = runner_.get();
  args.speaker = &speaker_;
  args.logger = &logger_;
  args.config = &config_;
  args.error = error;
  args.errorSize = sizeof error;
  agent_ = entry_ ? entry_->create(&args) : nullptr;
  if (!agent_) throw std::runtime_error(std::string("libagent: cannot create the Agent: ") + error);

  // The DCM calls these from its own real-time thread, before and after each 10 ms cycle.
  AL::ALModule* dcmModule = broker->getProxy("DCM")->getModule();
  preConnection_ = dcmModule->atPreProcess(boost::bind(&AgentModule::onPreProcess, this));
  postConnection_ = dcmModule->atPostProcess(boost::bind(&AgentModule::onPostProcess, this));
}

AgentModule::~AgentModule() {
  preConnection_.disconnect();
  postConnection_.disconnect();
  if (entry_ && agent_) entry_->destroy(agent_);
}

void AgentModule::onPreProcess() { agent_->preCycle(); }    // noexcept: never throws into NaoQi
void AgentModule::onPostProcess() { agent_->postCycle(); }

}  // namespace libagent
