// The generate command: C++ kinematics from a robot file (the `kinegen-generate`
// helper: the only one that loads GiNaC).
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
  std::string file, out = "generated", base, tip;
  bool json = false;
};

int run_generate(const GenerateOptions& o) {
  const ChainModel model = load_chain(o.file, o.base, o.tip);
  // The header names the file, not where it was: the same file gives the same
  // header from any directory, and through kinegen_add_robot.
  const auto files = gen::generate(model, std::filesystem::path(o.file).filename().string());
  gen::write_generated(files, o.out);
  const std::string dir = o.out + "/" + model.name;
  if (o.json) {
    std::cout << json{{"robot", model.name},
                      {"header", dir + "/" + model.name + ".hpp"},
                      {"javascript", dir + "/" + model.name + ".mjs"},
                      {"manifest", dir + "/manifest.json"},
                      {"manifest_content", json::parse(files.manifest)}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << fmt::format("generated {0}/{1}.hpp, {0}/{1}.mjs and {0}/manifest.json\n", dir, model.name);
    std::cout << files.ik_summary << "\n";
  }
  return 0;
}

}  // namespace

void add_generate_commands(CLI::App& app, Command& command) {
  auto generate = std::make_shared<GenerateOptions>();
  auto* generate_cmd = app.add_subcommand("generate", helper_description("generate"));
  generate_cmd->add_option("FILE", generate->file, "Robot file (YAML or URDF)")->required();
  as_output(generate_cmd->add_option("--out", generate->out, "Output directory (files go to DIR/<name>/)"));
  generate_cmd->add_option("--base", generate->base, "URDF: the chain's base link");
  generate_cmd->add_option("--tip", generate->tip, "URDF: the chain's tip link");
  generate_cmd->add_flag("--json", generate->json, "Print one JSON object");
  on_run(generate_cmd, command, generate, run_generate);
}

}  // namespace kinegen::cli
