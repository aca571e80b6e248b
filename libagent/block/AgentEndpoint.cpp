#include "block/AgentEndpoint.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <new>
#include <stdexcept>

#include "block/Futex.hpp"
#include "block/BlockClock.hpp"

namespace agentblock {

namespace {
constexpr mode_t kMode = 0600;  // digest §1.3.1 [C]: shm_open(..., 0600)
}  // namespace

AgentEndpoint::AgentEndpoint(const BlockNames& names) : names_(names) {
  checkNames(names_);
  const std::string& shm = names_.shm;

  // A block of that name already exists: replace it only if no live libagent serves it.
  {
    UniqueFd old(::shm_open(shm.c_str(), O_RDWR, 0));
    if (old) {
      if (byteLockedByOther(old.get(), kAgentLockByte)) {
        std::int32_t pid = 0;
        struct stat st {};
        if (::fstat(old.get(), &st) == 0 && static_cast<std::size_t>(st.st_size) >= sizeof(BlockHeader)) {
          Mapping m(old.get(), sizeof(BlockHeader), shm);
          pid = static_cast<const BlockHeader*>(m.get())->agentPid.load();
        }
        throw std::runtime_error("shared block " + shm + " is already served by a running libagent (pid " +
                                 std::to_string(pid) + "); give each Agent its own names");
      }
      ::shm_unlink(shm.c_str());  // stale: its libagent died
    }
  }

  fd_ = UniqueFd(::shm_open(shm.c_str(), O_RDWR | O_CREAT | O_EXCL, kMode));
  if (!fd_) throw std::runtime_error(errnoText("cannot create shared block " + shm));
  if (!tryLockByte(fd_.get(), kAgentLockByte)) {
    ::shm_unlink(shm.c_str());
    throw std::runtime_error("cannot take the libagent lock of " + shm);
  }
  if (::ftruncate(fd_.get(), static_cast<off_t>(sizeof(Block))) != 0) {
    const std::string why = errnoText("cannot size shared block " + shm);
    ::shm_unlink(shm.c_str());
    throw std::runtime_error(why);
  }
  struct stat st {};
  ::fstat(fd_.get(), &st);
  inode_ = st.st_ino;
  try {
    map_ = Mapping(fd_.get(), sizeof(Block), shm);
  } catch (...) {
    ::shm_unlink(shm.c_str());
    throw;
  }

  block_ = new (map_.get()) Block();
  block_->sensors.init();
  block_->commands.init();
  BlockHeader& h = block_->header;
  h.layoutVersion.store(kLayoutVersion, std::memory_order_relaxed);
  h.blockSize.store(static_cast<std::uint32_t>(sizeof(Block)), std::memory_order_relaxed);
  h.agentPid.store(static_cast<std::int32_t>(::getpid()), std::memory_order_relaxed);
  h.magic.store(kMagic, std::memory_order_release);  // last: the block is ready

  ::sem_unlink(names_.sem.c_str());  // a stale one would hold old posts
  sem_t* s = ::sem_open(names_.sem.c_str(), O_CREAT | O_EXCL, kMode, 0);
  if (s == SEM_FAILED) {
    const std::string why = errnoText("cannot create semaphore " + names_.sem);
    ::shm_unlink(shm.c_str());
    throw std::runtime_error(why);
  }
  sem_ = NamedSemaphore(s);
}

AgentEndpoint::~AgentEndpoint() {
  // Unlink only if the names are still ours (a newer libagent may have replaced a block it
  // believed stale; never pull its names away).
  UniqueFd cur(::shm_open(names_.shm.c_str(), O_RDONLY, 0));
  struct stat st {};
  if (cur && ::fstat(cur.get(), &st) == 0 && st.st_ino == inode_) {
    ::shm_unlink(names_.shm.c_str());
    ::sem_unlink(names_.sem.c_str());
  }
  if (block_) block_->header.magic.store(0, std::memory_order_release);
}

void AgentEndpoint::publishSensors() {
  block_->sensors.writeSlot().publishedNs = agentblock::nowNs();
  block_->sensors.publish();
  int value = 0;
  if (::sem_getvalue(sem_.get(), &value) == 0 && value > 0) return;  // a post is pending
  ::sem_post(sem_.get());
}

const CommandFrame* AgentEndpoint::takeCommands() {
  if (!block_->commands.take()) return nullptr;
  return &block_->commands.readSlot();
}

bool AgentEndpoint::waitForCommands(std::int64_t timeoutUs) {
  auto& word = block_->commands.stateWord();
  const std::int64_t deadline = agentblock::nowUs() + timeoutUs;
  while (true) {
    const std::uint32_t s = word.load(std::memory_order_acquire);
    if (s & TripleBuffer<CommandFrame>::kFresh) return true;
    const std::int64_t left = deadline - agentblock::nowUs();
    if (left <= 0) return false;
    futexWait(word, s, left);
  }
}

Hello AgentEndpoint::hello() const {
  const BlockHeader& h = block_->header;
  Hello out;
  out.count = h.helloCount.load(std::memory_order_acquire);
  out.layoutVersion = h.helloLayoutVersion.load(std::memory_order_relaxed);
  out.blockSize = h.helloBlockSize.load(std::memory_order_relaxed);
  out.pid = h.helloPid.load(std::memory_order_relaxed);
  return out;
}

bool AgentEndpoint::runswiftAttached() const { return byteLockedByOther(fd_.get(), kRunswiftLockByte); }

pid_t AgentEndpoint::lockHolderPid() const {
  const std::int32_t pid = ownerPid();
  return processHoldsLockByte(pid, fd_.get(), kRunswiftLockByte) ? pid : 0;
}

pid_t AgentEndpoint::lockHolderPidCached() const {
  const std::int32_t claim = ownerPid();
  if (claim != cachedClaim_ || cachedUses_++ % 100 == 0) {
    cachedClaim_ = claim;
    cachedHolder_ = lockHolderPid();
  }
  return cachedHolder_;
}

}  // namespace agentblock
