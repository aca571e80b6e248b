// Whether this test runs under a user-mode CPU emulator (QEMU's qemu-i386, which runs the robot
// build's tests here through binfmt_misc: this machine's kernel cannot run i386 programs, issue
// 19), and which one. Some things an emulator cannot give a test, for reasons that are its own
// and not runswift's (the tests that skip say which); everything else runs there as on a robot.
//
// How it is told: QEMU answers the guest's readlink("/proc/self/exe") itself with the guest
// program, but only for that spelling (and /proc/<pid>/exe); the kernel answers the others, and
// the kernel runs the emulator. So "/proc/thread-self/exe" or "/proc/self/./exe" naming another
// file than "/proc/self/exe" does means an emulator stands between us and the kernel; natively
// (x86-64, or i386 on a kernel that runs it) they all name the same file.
#pragma once

#include <unistd.h>

#include <string>

namespace testsupport {

// The emulator's path (e.g. "/usr/bin/qemu-i386-static"), or "" when the kernel runs us itself.
inline std::string userModeEmulator() {
  const auto link = [](const char* path) {
    char buf[4096];
    const ssize_t n = ::readlink(path, buf, sizeof buf - 1);
    return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
  };
  const std::string self = link("/proc/self/exe");
  for (const char* other : {"/proc/thread-self/exe", "/proc/self/./exe"}) {
    const std::string kernels = link(other);
    if (!kernels.empty() && !self.empty() && kernels != self) return kernels;
  }
  return {};
}

}  // namespace testsupport
