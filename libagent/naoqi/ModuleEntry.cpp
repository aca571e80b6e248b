// NaoQi's module loader contract: it dlopen()s libagent.so and calls _createModule with its
// broker (these two symbols are exported by core/libagent.map).
// NOT COMPILED HERE (no NaoQi SDK): see NaoqiDcm.hpp.
#include <alcommon/albroker.h>
#include <alcommon/albrokermanager.h>
#include <alcommon/almodule.h>

#include "naoqi/AgentModule.hpp"

extern "C" {

__attribute__((visibility("default"))) int _createModule(boost::shared_ptr<AL::ALBroker> broker) {
  AL::ALBrokerManager::setInstance(broker->fBrokerManager.lock());
  AL::ALBrokerManager::getInstance()->addBroker(broker);
  AL::ALModule::createModule<libagent::AgentModule>(broker, "agent");
  return 0;
}

__attribute__((visibility("default"))) int _closeModule() { return 0; }

}  // extern "C"
