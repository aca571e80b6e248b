#include "block/AgentClient.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <ctime>

#include "block/Futex.hpp"
#include "block/LayoutCheck.hpp"
#include "block/BlockClock.hpp"

namespace agentblock {

AgentClient::AgentClient(const AgentClientConfig& config) : config_(config) {
  checkNames(config_.names);
  if (config_.timeoutMs <= 0)
    throw std::invalid_argument("agent timeout must be positive, not " + std::to_string(config_.timeoutMs) + " ms");
  const std::string& shm = config_.names.shm;

  fd_ = UniqueFd(::shm_open(shm.c_str(), O_RDWR, 0));
  if (!fd_) {
    if (errno == ENOENT)
      throw AgentRefused("no shared block " + shm +
                         ": libagent is not running (NaoQi with libagent loaded, or the simulator) "
                         "or it uses other names");
    throw AgentRefused(errnoText("cannot open shared block " + shm));
  }
  struct stat st {};
  if (::fstat(fd_.get(), &st) != 0) throw AgentRefused(errnoText("cannot stat " + shm));
  const auto size = static_cast<std::size_t>(st.st_size);
  if (size < sizeof(BlockHeader))
    throw AgentRefused("shared block " + shm + " is " + std::to_string(size) +
                       " bytes, smaller than any libagent block header: not a libagent block, or "
                       "libagent is still creating it");
  map_ = Mapping(fd_.get(), size, shm);
  auto* header = static_cast<BlockHeader*>(map_.get());

  const std::uint64_t magic = header->magic.load(std::memory_order_acquire);
  if (magic == 0) throw AgentRefused("shared block " + shm + " is not initialised (libagent starting or stopped)");
  if (magic != kMagic) throw AgentRefused("shared block " + shm + " has the wrong magic number: not a libagent block");

  // The hello goes in before the layout check, so a libagent of another version sees us.
  const LayoutId ours = thisLayout();
  header->helloLayoutVersion.store(ours.version, std::memory_order_relaxed);
  header->helloBlockSize.store(ours.size, std::memory_order_relaxed);
  header->helloPid.store(static_cast<std::int32_t>(::getpid()), std::memory_order_relaxed);
  header->helloCount.fetch_add(1, std::memory_order_release);

  const LayoutId theirs{magic, header->layoutVersion.load(std::memory_order_relaxed),
                        header->blockSize.load(std::memory_order_relaxed)};
  if (auto why = layoutMismatch(theirs, "libagent", "runswift"))
    throw AgentRefused("refusing libagent's block " + shm + ": " + *why);
  if (size != sizeof(Block))
    throw AgentRefused("shared block " + shm + " is " + std::to_string(size) + " bytes but its header says " +
                       std::to_string(theirs.size));

  // A block whose libagent died (SIGKILL: NaoQi or the simulator killed) stays behind until the
  // next libagent replaces it; attaching to it would only time out (issue 20).
  if (!byteLockedByOther(fd_.get(), kAgentLockByte))
    throw AgentRefused("shared block " + shm +
                       " is stale: the libagent that made it is not running (stopped, or restarting)");
  if (!tryLockByte(fd_.get(), kRunswiftLockByte))
    throw AgentBusy("another runswift (pid " + std::to_string(header->ownerPid.load()) +
                       ") is attached to " + shm + "; only one runswift may drive a robot");
  block_ = static_cast<Block*>(map_.get());
  if (!TripleBuffer<SensorFrame>::valid(block_->sensors.state()) ||
      !TripleBuffer<CommandFrame>::valid(block_->commands.state()))
    throw AgentRefused("shared block " + shm + " is corrupt (triple-buffer state out of range)");
  header->ownerPid.store(static_cast<std::int32_t>(::getpid()), std::memory_order_release);

  sem_t* s = ::sem_open(config_.names.sem.c_str(), 0);
  if (s == SEM_FAILED)
    throw AgentRefused(errnoText("cannot open libagent's semaphore " + config_.names.sem));
  sem_ = NamedSemaphore(s);
}

AgentClient::~AgentClient() = default;  // closing the descriptor drops the runswift lock

bool AgentClient::replaced() const {
  if (!byteLockedByOther(fd_.get(), kAgentLockByte)) return true;  // its libagent is gone
  const UniqueFd now(::shm_open(config_.names.shm.c_str(), O_RDONLY, 0));
  if (!now) return errno == ENOENT;
  struct stat ours {}, theirs {};
  if (::fstat(fd_.get(), &ours) != 0 || ::fstat(now.get(), &theirs) != 0) return false;
  return ours.st_ino != theirs.st_ino || ours.st_dev != theirs.st_dev;
}

const SensorFrame& AgentClient::waitForFrame() {
  const std::int64_t deadlineUs = agentblock::nowUs() + config_.timeoutMs * 1000;
  while (!block_->sensors.take()) {
    const timespec deadline = agentblock::toTimespec(deadlineUs);
    if (::sem_clockwait(sem_.get(), CLOCK_MONOTONIC, &deadline) != 0) {
      if (errno == EINTR) continue;
      if (errno == ETIMEDOUT)
        throw AgentTimeout("no sensor frame from libagent for " + std::to_string(config_.timeoutMs) +
                           " ms on " + config_.names.shm + ": libagent stopped or was restarted");
      throw AgentTimeout(errnoText("waiting on " + config_.names.sem));
    }
  }
  // Posts for frames we just skipped over would wake us for nothing next time.
  while (::sem_trywait(sem_.get()) == 0) {
  }
  const SensorFrame& f = block_->sensors.readSlot();
  lastRead_ = f.sequence;
  block_->runswiftLastRead.store(lastRead_, std::memory_order_release);
  return f;
}

void AgentClient::publishCommands() {
  CommandFrame& c = block_->commands.writeSlot();
  c.sequence = ++commandsWritten_;
  c.basedOnSequence = lastRead_;
  c.flags = config_.requestControl ? kRequestControl : 0u;
  c.writerPid = static_cast<std::int32_t>(::getpid());
  c.writtenNs = agentblock::nowNs();
  block_->commands.publish();
  futexWakeAll(block_->commands.stateWord());
}

}  // namespace agentblock
