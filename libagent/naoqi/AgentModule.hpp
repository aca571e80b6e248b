// libagent as a NaoQi 1.x module (§3.1.1): NaoQi loads libagent.so (autoload.ini, module
// "agent", after the DCM, digest §5) and calls _createModule, which creates this ALModule. It
// builds a NaoqiDcm, a SystemCommandRunner and an Agent (through libagent_entry_points, the
// same entry point the DCM test host and the simulator use), and connects the Agent's
// preCycle/postCycle to the DCM's atPreProcess/atPostProcess.
//
// Configuration: /home/nao/data/libagent.cfg if it exists (keys agent.*, see
// core/AgentConfig.hpp and core/SystemCommandRunner.hpp); the defaults otherwise.
//
// NOT COMPILED HERE (no NaoQi SDK): see NaoqiDcm.hpp.
#pragma once

#include <alcommon/albroker.h>
#include <alcommon/almodule.h>

#include <boost/shared_ptr.hpp>
#include <memory>
#include <string>

#include "core/AgentEntry.hpp"
#include "core/AsyncLineSink.hpp"
#include "core/SystemCommandRunner.hpp"
#include "naoqi/NaoqiDcm.hpp"

namespace libagent {

class AgentModule : public AL::ALModule {
 public:
  AgentModule(boost::shared_ptr<AL::ALBroker> broker, const std::string& name);
  ~AgentModule() override;

 private:
  void onPreProcess();
  void onPostProcess();

  std::unique_ptr<NaoqiDcm> dcm_;
  std::unique_ptr<SystemCommandRunner> runner_;
  // The Agent (destroyed in ~AgentModule, before any member) logs and speaks through these.
  std::unique_ptr<AsyncLineSink> logLines_, spokenLines_;
  Speaker speaker_;
  Logger logger_;
  AgentConfig config_;
  const EntryPoints* entry_ = nullptr;
  AgentApi* agent_ = nullptr;
  ProcessSignalConnection preConnection_, postConnection_;
};

}  // namespace libagent
