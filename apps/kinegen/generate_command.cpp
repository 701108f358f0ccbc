// The generate command: kinematics code from a robot file in one of the
// generator's targets (the `kinegen-generate` helper: the only one that loads GiNaC).
#include <filesystem>
#include <fmt/format.h>

#include <iostream>

#include "cli.hpp"
#include "helper_commands.hpp"
#include "kinegen/generator/emit.hpp"
#include "kinegen/io/robot_file.hpp"

namespace kinegen::cli {

namespace {

struct GenerateOptions {
  std::string file, out = "generated", base, tip, loop, target = gen::targets().front().name, scalar = "double";
  bool json = false, require_ik = false;
};

// "a, b and c"
std::string listed(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + items[i];
  return out;
}

int run_generate(const GenerateOptions& o) {
  gen::TargetOptions options;
  gen::find_target(o.target);  // a bad --target or --scalar before any work
  options.scalar = gen::scalar_type_option(o.scalar);
  options.require_ik = o.require_ik;
  // --loop A:B: the loop's chain (link B in link A's frame through the tree), generated as any chain.
  const auto [base, tip] = o.loop.empty() ? std::pair{o.base, o.tip} : loop_links({o.file, o.base, o.tip, o.loop});
  const ChainModel model = load_chain(o.file, base, tip, !o.loop.empty());
  // The code names the file, not where it was: the same file gives the same
  // code from any directory, and through kinegen_add_robot.
  options.source_file = std::filesystem::path(o.file).filename().string();
  const gen::GeneratedFiles files = gen::generate(model, o.target, options);
  gen::write_generated(files, o.out);
  std::vector<std::string> paths;
  for (const gen::GeneratedFile& f : files.files) paths.push_back(o.out + "/" + f.path);
  if (o.json) {
    json out = {{"robot", model.name}, {"target", o.target}, {"scalar", o.scalar}, {"files", paths}, {"ik", files.summary}};
    for (const gen::GeneratedFile& f : files.files) {
      if (std::filesystem::path(f.path).filename() == "manifest.json") out["manifest_content"] = json::parse(f.content);
    }
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << "generated " << listed(paths) << "\n" << files.summary << "\n";
  }
  return 0;
}

std::string target_help() {
  std::string help = "What to generate (default " + std::string(gen::targets().front().name) + "):";
  for (const gen::Target& t : gen::targets()) help += fmt::format("\n  {}: {}", t.name, t.description);
  return help;
}

}  // namespace

void add_generate_commands(CLI::App& app, Command& command) {
  auto generate = std::make_shared<GenerateOptions>();
  auto* generate_cmd = app.add_subcommand("generate", helper_description("generate"));
  generate_cmd->add_option("FILE", generate->file, "Robot file (YAML or URDF)")->required();
  as_output(generate_cmd->add_option("--out", generate->out, "Output directory (files go to DIR/<name>/)"));
  generate_cmd->add_option("--target", generate->target, target_help());
  generate_cmd->add_option("--scalar", generate->scalar, "The C target's floating-point type: double (default) or float");
  generate_cmd->add_flag("--require-ik", generate->require_ik,
                         "Refuse (exit 2, nothing written) a robot whose IK the target cannot give in closed form");
  generate_cmd->add_option("--base", generate->base, "URDF: the chain's base link");
  generate_cmd->add_option("--tip", generate->tip, "URDF: the chain's tip link");
  generate_cmd->add_option("--loop", generate->loop,
                           "URDF tree: the loop A:B instead of a chain, link B in link A's frame through their common "
                           "ancestor (docs/trees.md)");
  generate_cmd->add_flag("--json", generate->json, "Print one JSON object");
  on_run(generate_cmd, command, generate, run_generate);
}

}  // namespace kinegen::cli
