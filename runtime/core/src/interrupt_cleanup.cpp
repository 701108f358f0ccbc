#include "kinegen/core/internal/interrupt_cleanup.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <mutex>

namespace kinegen {

namespace {

constexpr int kSlots = 32;
constexpr int kPathBytes = 4096;
enum State : int { kFree, kClaimed, kReady };

struct Slot {
  std::atomic<int> state{kFree};
  char path[kPathBytes];
};
Slot slots[kSlots];
std::atomic<pid_t> child{0};

// Removes everything below the directory open as `fd` (closes it), depth
// first, with getdents64 into a stack buffer (no allocation). A pass that
// removes nothing ends it (an entry that cannot be removed stays).
void remove_below(int fd, int depth) {
  alignas(8) char buffer[4096];
  for (bool removed = true; removed;) {
    removed = false;
    ::lseek(fd, 0, SEEK_SET);
    for (long n; (n = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer)) > 0;) {
      for (long at = 0; at < n;) {
        const auto* entry = reinterpret_cast<const struct dirent64*>(buffer + at);
        at += entry->d_reclen;
        const char* name = entry->d_name;
        if (std::strcmp(name, ".") == 0 || std::strcmp(name, "..") == 0) continue;
        if (entry->d_type == DT_DIR && depth < 64) {
          const int sub = ::openat(fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW);
          if (sub >= 0) remove_below(sub, depth + 1);
          removed = ::unlinkat(fd, name, AT_REMOVEDIR) == 0 || removed;
        } else {
          removed = ::unlinkat(fd, name, 0) == 0 || removed;
        }
      }
    }
  }
  ::close(fd);
}

void remove_path(const char* path) {
  if (::unlink(path) == 0) return;
  const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW);
  if (fd < 0) return;
  remove_below(fd, 0);
  ::rmdir(path);
}

// Stops the child's process group and waits (up to about 5 s) until none of
// it is left, so that nothing writes into a scratch directory after it is removed.
void stop_child() {
  const pid_t pid = child.load();
  if (pid == 0) return;
  ::kill(-pid, SIGTERM);
  const struct timespec pause = {0, 10 * 1000 * 1000};
  for (int i = 0; i < 500; ++i) {
    int status = 0;
    ::waitpid(pid, &status, WNOHANG);  // reaps the child itself: the group ends when every member has
    if (::kill(-pid, 0) != 0) return;
    ::nanosleep(&pause, nullptr);
  }
  ::kill(-pid, SIGKILL);
}

void on_signal(int signal) {
  stop_child();
  for (Slot& s : slots) {
    if (s.state.load() == kReady) remove_path(s.path);
  }
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

sigset_t interrupt_signals() {
  sigset_t set;
  sigemptyset(&set);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, s);
  return set;
}

}  // namespace

void install_interrupt_cleanup() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct sigaction action {};
    action.sa_handler = on_signal;
    action.sa_mask = interrupt_signals();  // one cleanup at a time
    for (int s : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(s, &action, nullptr);
  });
}

SignalsHeld::SignalsHeld() {
  const sigset_t set = interrupt_signals();
  ::pthread_sigmask(SIG_BLOCK, &set, &previous_);
}

SignalsHeld::~SignalsHeld() { ::pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }

RemovedOnSignal::RemovedOnSignal(const std::string& path) : path_(path) { claim(); }

RemovedOnSignal::RemovedOnSignal(Create what, std::string pattern) {
  const SignalsHeld held;
  if (what == Create::File) {
    fd_ = ::mkstemp(pattern.data());
    created_ = fd_ >= 0;
  } else {
    created_ = ::mkdtemp(pattern.data()) != nullptr;
  }
  path_ = pattern;
  if (created_) claim();
}

void RemovedOnSignal::claim() {
  if (path_.size() >= kPathBytes) return;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (slots[i].state.compare_exchange_strong(expected, kClaimed)) {
      std::memcpy(slots[i].path, path_.c_str(), path_.size() + 1);
      slots[i].state.store(kReady);
      slot_ = i;
      return;
    }
  }
}

RemovedOnSignal::~RemovedOnSignal() {
  if (slot_ >= 0) slots[slot_].state.store(kFree);
}

void set_interrupted_child(pid_t pid) { child.store(pid); }

}  // namespace kinegen
