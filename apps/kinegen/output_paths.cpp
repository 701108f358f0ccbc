// The one check that no output of a command overwrites one of its inputs or
// another of its outputs (issue 29 item 5), after resolving the paths.
#include <fmt/format.h>

#include <filesystem>
#include <set>

#include "arguments.hpp"
#include "cli.hpp"

namespace kinegen::cli {

namespace {

namespace fs = std::filesystem;

std::set<const CLI::Option*>& outputs() {
  static std::set<const CLI::Option*> registered;
  return registered;
}

std::set<const CLI::Option*>& glob_inputs() {
  static std::set<const CLI::Option*> registered;
  return registered;
}

struct PathOption {
  std::string option, path;
  fs::path resolved;
};

// The path with symlinks, "." and ".." resolved as far as it exists.
fs::path resolved(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? fs::path(path).lexically_normal() : p;
}

bool same_file(const PathOption& a, const PathOption& b) {
  std::error_code ec;
  if (fs::exists(a.resolved, ec) && fs::exists(b.resolved, ec)) return fs::equivalent(a.resolved, b.resolved, ec);
  return a.resolved == b.resolved;
}

std::string name_of(const CLI::Option* o) {
  return o->get_positional() && o->get_lnames().empty() ? o->get_name(true, false) : "--" + o->get_lnames().front();
}

// Every given option of the chosen subcommands (with their option groups):
// outputs as registered, inputs for any value that names an existing file and
// every file a glob pattern (as_glob_input) matches.
void collect(const CLI::App* app, std::vector<PathOption>& ins, std::vector<PathOption>& outs) {
  for (const CLI::Option* o : app->get_options()) {
    if (o->count() == 0) continue;
    const bool output = outputs().count(o) > 0;
    for (const std::string& value : o->results()) {
      std::error_code ec;
      if (value.empty()) continue;
      if (glob_inputs().count(o)) {
        for (const std::string& file : sorted_glob(value)) ins.push_back({name_of(o), file, resolved(file)});
      } else if (output) {
        outs.push_back({name_of(o), value, resolved(value)});
      } else if (fs::is_regular_file(value, ec)) {
        ins.push_back({name_of(o), value, resolved(value)});
      }
    }
  }
  for (const CLI::App* sub : app->get_subcommands([](const CLI::App* a) { return a->get_name().empty() || a->parsed(); })) {
    collect(sub, ins, outs);
  }
}

}  // namespace

CLI::Option* as_output(CLI::Option* option) {
  outputs().insert(option);
  return option;
}

CLI::Option* as_glob_input(CLI::Option* option) {
  glob_inputs().insert(option);
  return option;
}

void check_output_paths(const CLI::App& app) {
  std::vector<PathOption> ins, outs;
  for (const CLI::App* sub : app.get_subcommands()) collect(sub, ins, outs);
  for (std::size_t i = 0; i < outs.size(); ++i) {
    for (const PathOption& in : ins) {
      if (same_file(outs[i], in)) {
        throw UsageError(fmt::format("{} '{}' is the input {} ('{}'): an output may not overwrite an input; write it elsewhere",
                                     outs[i].option, outs[i].path, in.option, in.path));
      }
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (same_file(outs[i], outs[j])) {
        throw UsageError(fmt::format("{} '{}' and {} '{}' are the same file: each output needs its own path", outs[j].option,
                                     outs[j].path, outs[i].option, outs[i].path));
      }
    }
  }
}

}  // namespace kinegen::cli
