// Output that never leaves a half-written or clobbered file: the text goes to a
// temporary file in the target's directory, which is renamed over the target
// only once it is complete. A failure leaves an existing target untouched and
// no temporary behind.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace kinegen {

// Throws OutputError (file_error.hpp) naming the path and the cause: a missing
// or unwritable directory, a target that exists but is not a regular file, a
// failed write.
void write_file_atomically(const std::string& path, const std::string& text);

// Checks up front that each path can be written (for commands that write
// several files: refuse before anything is written). Throws OutputError.
void check_writable(const std::vector<std::string>& paths);

// Checks up front that `dir` can be made an output directory, creating
// nothing: throws OutputError naming it when a file of that name (or of a
// parent's name) is in the way, or when its parent directory does not exist
// (an output directory is made, never the tree above it: as for an output
// file). For commands that write a report after long work.
void check_output_directory(const std::string& dir);
// Creates the directory `dir` for outputs (its parent must exist). Throws
// OutputError naming it when check_output_directory refuses it or the
// directory cannot be created.
void make_output_directory(const std::string& dir);

class RemovedOnSignal;

// The new files of an output directory (a report) written all at once: they
// go into a hidden stage inside `dir`, and commit() moves them in only after
// checking that every target can take its file. Without commit (an error, an
// interrupt) `dir` gets no new file, and a directory made for it is removed.
// `files` names the files the caller will write, when it knows them: their targets are checked at once as commit
// checks them, so that a run of minutes is refused before its work, not at its end.
class StagedDirectory {
 public:
  // OutputError when dir cannot be made or written, or a file of `files` could not replace its target
  explicit StagedDirectory(const std::string& dir, const std::vector<std::string>& files = {});
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;
  const std::string& path() const { return stage_; }  // where to write the files
  void commit();  // OutputError naming a target that cannot be replaced (then nothing is moved)

 private:
  std::string dir_, stage_;
  bool created_ = false;  // dir did not exist before
  std::unique_ptr<RemovedOnSignal> interrupted_;
};

}  // namespace kinegen
