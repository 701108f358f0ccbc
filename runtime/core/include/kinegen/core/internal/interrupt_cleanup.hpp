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

#include <signal.h>
#include <sys/types.h>

#include <string>

namespace kinegen {

void install_interrupt_cleanup();

// Holds SIGINT, SIGTERM and SIGHUP for as long as it lives (one that arrives
// meanwhile is delivered when it ends), so that two steps the handler must see
// together (a temporary created and registered, a child started and recorded)
// are one step to it.
class SignalsHeld {
 public:
  SignalsHeld();
  ~SignalsHeld();
  SignalsHeld(const SignalsHeld&) = delete;
  SignalsHeld& operator=(const SignalsHeld&) = delete;
  const sigset_t& previous() const { return previous_; }  // the mask before (for a child to start with)

 private:
  sigset_t previous_;
};

// A path removed (a file, or a directory recursively) when the process is
// interrupted, for as long as the object lives. It does not remove the path
// itself: its owner does.
class RemovedOnSignal {
 public:
  // Registers an existing path.
  explicit RemovedOnSignal(const std::string& path);
  // Creates a unique file (mkstemp, open as fd()) or directory (mkdtemp) from
  // `pattern`, whose last six characters are XXXXXX, and registers it, with
  // the signals held between the two: no interrupt finds it unregistered.
  // created() is false (errno set) when it could not be created.
  enum class Create { File, Directory };
  RemovedOnSignal(Create what, std::string pattern);
  ~RemovedOnSignal();
  RemovedOnSignal(const RemovedOnSignal&) = delete;
  RemovedOnSignal& operator=(const RemovedOnSignal&) = delete;

  bool created() const { return created_; }
  const std::string& path() const { return path_; }
  int fd() const { return fd_; }  // Create::File: the open file, which the caller closes; else -1

 private:
  void claim();
  std::string path_;
  int slot_ = -1;  // -1 when every slot was taken (the path is then not covered)
  int fd_ = -1;
  bool created_ = true;
};

// The child process run_program is waiting for (0: none); the handler stops
// its process group.
void set_interrupted_child(pid_t pid);

}  // namespace kinegen
