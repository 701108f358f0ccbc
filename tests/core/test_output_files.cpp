// Outputs that never leave a partial or clobbered result: an atomic file keeps
// the mode of the file it replaces, a staged directory moves all its files in
// or none, and an interrupted process removes its registered temporaries.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "kinegen/core/atomic_file.hpp"
#include "kinegen/core/file_error.hpp"
#include "kinegen/core/internal/interrupt_cleanup.hpp"

namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(OutputFiles, AtomicWriteKeepsTheModeOfTheFileItReplaces) {
  const fs::path file = fresh("kinegen_atomic_mode") / "secret.yaml";
  std::ofstream(file) << "old\n";
  ::chmod(file.c_str(), 0600);
  kinegen::write_file_atomically(file.string(), "new\n");
  struct stat s {};
  ASSERT_EQ(::stat(file.c_str(), &s), 0);
  EXPECT_EQ(s.st_mode & 0777, 0600u);
  std::ifstream in(file);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "new");
}

TEST(OutputFiles, StagedDirectoryMovesEveryFileInOrNone) {
  const fs::path root = fresh("kinegen_staged");
  {  // no commit (an error on the way): nothing new, and the directory made for it is gone
    kinegen::StagedDirectory staged((root / "report").string());
    kinegen::write_file_atomically((fs::path(staged.path()) / "a.json").string(), "{}\n");
  }
  EXPECT_FALSE(fs::exists(root / "report"));
  fs::create_directories(root / "kept" / "b.html");  // a target that cannot be replaced
  std::ofstream(root / "kept" / "old.txt") << "old\n";
  {
    kinegen::StagedDirectory staged((root / "kept").string());
    kinegen::write_file_atomically((fs::path(staged.path()) / "a.json").string(), "{}\n");
    kinegen::write_file_atomically((fs::path(staged.path()) / "b.html").string(), "<p>\n");
    EXPECT_THROW(staged.commit(), kinegen::OutputError);
  }
  EXPECT_FALSE(fs::exists(root / "kept" / "a.json"));  // checked before anything moved
  EXPECT_TRUE(fs::exists(root / "kept" / "old.txt"));
  fs::remove_all(root / "kept" / "b.html");
  {
    kinegen::StagedDirectory staged((root / "kept").string());
    kinegen::write_file_atomically((fs::path(staged.path()) / "a.json").string(), "{}\n");
    staged.commit();
  }
  EXPECT_TRUE(fs::exists(root / "kept" / "a.json"));
  int entries = 0;
  for (const auto& e : fs::directory_iterator(root / "kept")) entries += e.path().filename().string()[0] == '.' ? 100 : 1;
  EXPECT_EQ(entries, 2) << "a stage was left behind";
}

TEST(OutputFiles, AnInterruptedProcessRemovesItsTemporaries) {
  const fs::path root = fresh("kinegen_interrupt");
  const fs::path scratch = root / "scratch";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {  // the child: a scratch tree and a temporary file, then SIGTERM
    kinegen::install_interrupt_cleanup();
    fs::create_directories(scratch / "build" / "deep");
    for (int i = 0; i < 300; ++i) std::ofstream(scratch / "build" / ("f" + std::to_string(i))) << i;
    std::ofstream(scratch / "build" / "deep" / "x.o") << "x";
    std::ofstream(root / ".out.csv.tmp") << "partial";
    const kinegen::RemovedOnSignal dir(scratch.string()), file((root / ".out.csv.tmp").string());
    ::raise(SIGTERM);
    ::_exit(0);  // not reached: the handler raises SIGTERM again with its default action
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << "status " << status;
  EXPECT_FALSE(fs::exists(scratch));
  EXPECT_FALSE(fs::exists(root / ".out.csv.tmp"));
}

// A signal at any moment of a write leaves no temporary: the child writes small
// files as fast as it can (creating, registering, renaming its temporaries) and
// is interrupted 500 times at random moments. Before a temporary was created
// and registered in one step to the handler, a signal between the two left it.
TEST(OutputFiles, ASignalAtAnyMomentOfAWriteLeavesNoTemporary) {
  const fs::path root = fresh("kinegen_interrupt_stress");
  std::mt19937 rng(7);
  int interrupted = 0;
  for (int round = 0; round < 500; ++round) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      kinegen::install_interrupt_cleanup();
      for (int i = 0;; ++i) kinegen::write_file_atomically((root / "out.csv").string(), std::to_string(i));
    }
    ::usleep(300 + rng() % 1000);
    ::kill(pid, SIGTERM);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    interrupted += WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM;
    for (const auto& e : fs::directory_iterator(root)) {
      ASSERT_EQ(e.path().filename(), "out.csv") << "round " << round << " left " << e.path();
    }
  }
  EXPECT_EQ(interrupted, 500);
}

}  // namespace
