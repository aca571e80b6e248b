// NOT COMPILED HERE (no NaoQi SDK): see NaoqiDcm.hpp.
#include "naoqi/AgentModule.hpp"

#include <alproxies/altexttospeechproxy.h>
#include <sys/stat.h>

#include <boost/bind.hpp>
#include <boost/program_options.hpp>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace po = boost::program_options;

namespace libagent {

namespace {
const char* kConfigFile = "/home/nao/data/libagent.cfg";
constexpr std::uintmax_t kConfigMaxBytes = 64u << 10;

// The config file's text, nullopt if there is none. As every reader of the project (issue 20):
// a regular file of bounded size, so /dev/zero or a FIFO cannot hang NaoQi's start.
std::optional<std::string> readConfig(const char* path) {
  struct stat st {};
  if (::stat(path, &st) != 0) return std::nullopt;
  const std::string where = std::string("libagent config ") + path + ": ";
  if (!S_ISREG(st.st_mode)) throw std::runtime_error(where + "not a regular file");
  if (static_cast<std::uintmax_t>(st.st_size) > kConfigMaxBytes)
    throw std::runtime_error(where + "too large (the limit is 64 KiB)");
  std::ifstream in(path);
  if (!in) throw std::runtime_error(where + "cannot open");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

const char* tag(LogLevel level) {
  return level == LogLevel::Error ? "ERROR" : level == LogLevel::Warning ? "WARNING" : "INFO";
}
}  // namespace

AgentModule::AgentModule(boost::shared_ptr<AL::ALBroker> broker, const std::string& name)
    : AL::ALModule(broker, name) {
  setModuleDescription("runswift's bridge to the DCM: shared memory, safety sit, buttons, LEDs");

  po::options_description desc("libagent");
  addAgentOptions(desc);
  addSystemCommandOptions(desc);
  po::variables_map vm;
  // A regular file of bounded size, or absent (issue 20: no reader takes /dev/zero).
  if (const auto text = readConfig(kConfigFile)) {
    std::istringstream file(*text);
    po::store(po::parse_config_file(file, desc), vm);
  }
  po::notify(vm);
  config_ = agentConfig(vm);

  // The Agent logs and speaks from the DCM's thread: both go through a worker thread
  // (core/AsyncLineSink.hpp). Log lines go to NaoQi's stderr (naoqi.log on the robot); warnings
  // are spoken by NaoQi's own text-to-speech, which the robot has whatever runswift does.
  logLines_.reset(new AsyncLineSink([](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); },
                                    /*capacity=*/256));
  auto tts = std::make_shared<AL::ALTextToSpeechProxy>(broker);
  spokenLines_.reset(new AsyncLineSink([tts](const std::string& text) { tts->say(text); },
                                       /*capacity=*/4));  // a sentence takes seconds: keep few
  speaker_ = [this](std::string_view text) { spokenLines_->push(text); };
  logger_ = [this](LogLevel level, std::string_view line) {
    logLines_->push(std::string(tag(level)) + " " + std::string(line));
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
