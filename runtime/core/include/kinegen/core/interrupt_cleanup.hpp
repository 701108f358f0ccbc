// Temporaries that an interrupted run does not leave behind. A path held by a
// RemovedOnSignal (a temporary file being written, a scratch directory) and a
// running child process are removed and stopped when the process gets SIGINT,
// SIGTERM or SIGHUP, once install_interrupt_cleanup() has been called; the
// signal is then raised again with its default action, so the exit status
// still says which signal ended the run. The handler is async-signal-safe
// (unlinkat, getdents64, kill): nothing it calls allocates or locks.
//
// Only programs install the handlers (the CLI's main): a library must not take
// SIGINT from its host (Python's KeyboardInterrupt).
#pragma once

#include <sys/types.h>

#include <string>

namespace kinegen {

void install_interrupt_cleanup();

// Registers `path` (a file or a directory, removed recursively) for as long as
// the object lives. It does not remove the path itself: its owner does.
class RemovedOnSignal {
 public:
  explicit RemovedOnSignal(const std::string& path);
  ~RemovedOnSignal();
  RemovedOnSignal(const RemovedOnSignal&) = delete;
  RemovedOnSignal& operator=(const RemovedOnSignal&) = delete;

 private:
  int slot_;  // -1 when every slot was taken (the path is then not covered)
};

// The child process run_program is waiting for (0: none); the handler stops
// its process group.
void set_interrupted_child(pid_t pid);

}  // namespace kinegen
