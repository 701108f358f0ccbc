#include "kinegen/core/atomic_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "kinegen/core/file_error.hpp"
#include "kinegen/core/internal/interrupt_cleanup.hpp"

namespace kinegen {

namespace fs = std::filesystem;

namespace {

fs::path directory_of(const fs::path& path) {
  const fs::path parent = path.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

void check_one(const fs::path& path) {
  std::error_code ec;
  const fs::path dir = directory_of(path);
  if (!fs::is_directory(dir, ec)) {
    throw OutputError(path.string() + ": cannot write: directory '" + dir.string() + "' does not exist");
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw OutputError(path.string() + ": cannot write: directory '" + dir.string() + "' is not writable");
  }
  const fs::file_status status = fs::symlink_status(path, ec);
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    throw OutputError(path.string() + ": cannot write: it exists and is not a regular file");
  }
}

}  // namespace

void check_writable(const std::vector<std::string>& paths) {
  for (const auto& p : paths) {
    if (!p.empty()) check_one(p);
  }
}

void check_output_directory(const std::string& dir) {
  std::error_code ec;
  for (fs::path p = fs::path(dir); !p.empty(); p = p.parent_path()) {
    const fs::file_status status = fs::status(p, ec);
    if (fs::exists(status) && !fs::is_directory(status)) {
      throw OutputError(dir + ": cannot create the output directory: '" + p.string() + "' is a file, not a directory");
    }
    if (p == p.parent_path()) break;
  }
  // As for an output file (check_one): the directory is made, never the tree above it.
  fs::path normal = fs::path(dir).lexically_normal();
  if (!normal.has_filename()) normal = normal.parent_path();  // "out/"
  const fs::path parent = directory_of(normal);
  if (!fs::exists(dir, ec) && !fs::is_directory(parent, ec)) {
    throw OutputError(dir + ": cannot create the output directory: directory '" + parent.string() + "' does not exist");
  }
}

void make_output_directory(const std::string& dir) {
  check_output_directory(dir);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) fs::create_directory(dir, ec);
  if (ec) throw OutputError(dir + ": cannot create the output directory: " + ec.message());
}

void write_file_atomically(const std::string& path_text, const std::string& text) {
  const fs::path path(path_text);
  check_one(path);
  const RemovedOnSignal interrupted(RemovedOnSignal::Create::File,
                                    (directory_of(path) / ("." + path.filename().string() + ".XXXXXX")).string());
  if (!interrupted.created()) throw OutputError(path_text + ": cannot create a temporary file beside it");
  const int fd = interrupted.fd();
  const fs::path temporary(interrupted.path());
  bool ok = true;
  for (std::size_t done = 0; ok && done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    ok = n > 0;
    if (ok) done += static_cast<std::size_t>(n);
  }
  ok = ::fsync(fd) == 0 && ok;
  ok = ::close(fd) == 0 && ok;
  // mkstemp creates the file 0600; outputs are ordinary files (0666 less the
  // umask), or keep the mode of the file they replace.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  struct stat existing {};
  const bool replaces = ::stat(path.c_str(), &existing) == 0 && S_ISREG(existing.st_mode);
  ::chmod(temporary.c_str(), replaces ? (existing.st_mode & 07777) : (0666 & ~mask));
  std::error_code ec;
  if (ok) fs::rename(temporary, path, ec);
  if (!ok || ec) {
    fs::remove(temporary, ec);
    throw OutputError(path_text + ": cannot write: " + (ok ? "rename failed" : "write failed (disk full?)"));
  }
}

StagedDirectory::StagedDirectory(const std::string& dir, const std::vector<std::string>& files) : dir_(dir) {
  std::error_code ec;
  created_ = !fs::exists(dir, ec);
  check_output_directory(dir);  // its own message first (a file in its place, a missing parent)
  if (!created_) {
    for (const std::string& name : files) check_one(fs::path(dir) / name);
  }
  make_output_directory(dir);
  interrupted_ =
      std::make_unique<RemovedOnSignal>(RemovedOnSignal::Create::Directory, (fs::path(dir) / ".kinegen-stage-XXXXXX").string());
  if (!interrupted_->created()) {
    if (created_) fs::remove(dir, ec);
    throw OutputError(dir + ": cannot write into the output directory");
  }
  stage_ = interrupted_->path();
}

StagedDirectory::~StagedDirectory() {
  std::error_code ec;
  fs::remove_all(stage_, ec);
  if (created_ && fs::is_empty(dir_, ec)) fs::remove(dir_, ec);
}

void StagedDirectory::commit() {
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(stage_)) files.push_back(e.path().filename());
  for (const fs::path& name : files) check_one(fs::path(dir_) / name);
  for (const fs::path& name : files) {
    std::error_code ec;
    fs::rename(fs::path(stage_) / name, fs::path(dir_) / name, ec);
    if (ec) throw OutputError((fs::path(dir_) / name).string() + ": cannot write: " + ec.message());
  }
  created_ = false;
}

}  // namespace kinegen
