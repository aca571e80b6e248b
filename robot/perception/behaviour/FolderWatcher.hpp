// §3.3.1 automatic reloading: inotify on the behaviour folder and its sub-folders (skills/,
// roles/, ...). Perception polls it once a cycle without blocking; a change to a .py file
// (written, touched, moved in or out, deleted) makes changed() true once.
//
// The report used select() and a read() per cycle on one watched directory; this watches every
// sub-folder too (the 2010 tree was flat) and picks up folders created later, and ignores
// __pycache__ and hidden folders (editors' swap files, byte-code) so only source changes count.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace behaviour {

class FolderWatcher {
 public:
  // Throws std::runtime_error naming the folder if it cannot be watched.
  explicit FolderWatcher(std::string folder);
  ~FolderWatcher();
  FolderWatcher(const FolderWatcher&) = delete;
  FolderWatcher& operator=(const FolderWatcher&) = delete;

  // Reads every pending event (never blocks). True if a .py file changed since the last call.
  bool changed();
  // The .py files named by the events of the last changed() that returned true.
  const std::vector<std::string>& lastChanges() const { return lastChanges_; }

 private:
  void watchTree(const std::string& dir);

  std::string folder_;
  int fd_ = -1;
  std::map<int, std::string> dirs_;  // watch descriptor -> folder
  std::vector<std::string> lastChanges_;
};

}  // namespace behaviour
