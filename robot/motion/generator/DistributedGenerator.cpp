#include "motion/generator/DistributedGenerator.hpp"

#include <filesystem>

#include "motion/generator/ActionGenerator.hpp"
#include "motion/generator/ClippedGenerator.hpp"
#include "motion/generator/DeadGenerator.hpp"
#include "motion/generator/FallGuardGenerator.hpp"
#include "motion/walk/WalkGenerators.hpp"
#include "motion/generator/StandGenerator.hpp"
#include "utils/llog.hpp"

using Body = ActionCommand::Body;

DistributedGenerator::DistributedGenerator() {
  set(Body::DEAD, std::make_shared<DeadGenerator>());
}

void DistributedGenerator::set(ActionType a, std::shared_ptr<Generator> g, bool usesHead) {
  slots_[a] = {std::move(g), usesHead};
}

DistributedGenerator::ActionType DistributedGenerator::resolve(ActionType wanted) {
  if (wanted == Body::NONE) return current_;
  if (slots_[wanted].generator) return wanted;
  if (!warned_[wanted]) {
    llog(WARNING) << "motion: no generator for " << ActionCommand::name(wanted)
                  << " in this build; standing instead";
    warned_[wanted] = true;
  }
  return slots_[Body::STAND].generator ? Body::STAND : Body::DEAD;
}

void DistributedGenerator::switchTo(ActionType a) {
  current_ = a;
  slots_[a].generator->reset();
}

JointValues DistributedGenerator::makeJoints(const ActionCommand::All& request,
                                             const SensorValues& sensors, Odometry& odometry) {
  const ActionType wanted = resolve(request.body.actionType);
  if (wanted != current_) {
    Generator& running = *slots_[current_].generator;
    if (slots_[wanted].generator == slots_[current_].generator) {
      // Two actions served by one generator (FAST and WALK are both FastWalk unless motion.walk
      // is Slow): it goes on with the new request. Stopping it first brought the robot to a
      // standstill and reset it into a fresh start each time GotoPoint changed between its
      // states A and B (§7.5.1), ~2.5 s lost at every tour waypoint, and the walk-off after
      // it fell in most realistic-profile tours (issue 16).
      current_ = wanted;
    } else if (ActionCommand::priority(wanted) > ActionCommand::priority(current_)) {
      switchTo(wanted);  // §6.3.3: a higher priority interrupts at once
    } else {
      running.stop();
      if (!running.isActive()) switchTo(wanted);
    }
  }
  JointValues j = slots_[current_].generator->makeJoints(request, sensors, odometry);
  if (!slots_[current_].usesHead && current_ != Body::DEAD)
    head_.apply(request.head, sensors, j);
  else
    head_.reset();  // pick up from the measured head angles when control returns
  return j;
}

bool DistributedGenerator::isActive() const { return slots_[current_].generator->isActive(); }
void DistributedGenerator::stop() { slots_[current_].generator->stop(); }
void DistributedGenerator::reset() {
  current_ = Body::DEAD;
  for (auto& s : slots_)
    if (s.generator) s.generator->reset();
  head_.reset();
}

std::unique_ptr<Generator> makeStandardGenerators(const std::string& posDirectory,
                                                  const walk::WalkConfig& walks) {
  auto d = std::make_unique<DistributedGenerator>();
  const walk::StandConfig& s = walks.stand;
  d->set(Body::STAND, std::make_shared<StandGenerator>(s.standMinMs, s.standSpeed, s.standStiffness));
  d->set(Body::INITIAL, std::make_shared<StandGenerator>(s.initialMinMs, s.initialSpeed, s.initialStiffness));
  d->set(Body::REF_PICKUP, std::make_shared<StandGenerator>(s.pickupMinMs, s.pickupSpeed, s.pickupStiffness));
  namespace fs = std::filesystem;
  const std::pair<Body::ActionType, const char*> scripts[] = {
      {Body::GETUP_FRONT, "getupFront.pos"}, {Body::GETUP_BACK, "getupBack.pos"},
      {Body::GOALIE_SIT, "goalieSit.pos"}};
  for (const auto& [action, file] : scripts) {
    const fs::path p = fs::path(posDirectory) / file;
    if (!fs::exists(p)) {
      llog(WARNING) << "motion: " << p.string() << " not found; " << ActionCommand::name(action)
                    << " unavailable";
      continue;
    }
    // A bad script is an error the user must see: PosFileError propagates to the caller.
    d->set(action, std::make_shared<ActionGenerator>(file, loadPosFile(p.string())),
           action != Body::GOALIE_SIT);
  }
  walk::addWalkGenerators(*d, walks);
  // §7.4: a fall goes limp and the robot gets up by itself, whatever behaviour asks.
  return std::make_unique<ClippedGenerator>(std::make_unique<FallGuardGenerator>(std::move(d)));
}
