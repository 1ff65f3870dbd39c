#include <filesystem>
#include <fstream>
#include <iostream>

#include "executive/cli/commands.hpp"
#include "executive/cli/flag_checks.hpp"
#include "executive/generate/rearrangement_scenario.hpp"

namespace pabt::cli {

namespace {

struct GenerateArgs {
  int objects = 1;
  std::uint64_t seed = 1;
  bool no_mover = false;
  int row_length = 0;
  std::string urdf;
  std::string out;
};

// The robot of the source tree this program was built from, absolute: a generated file may be
// written anywhere (a scratch folder of the scaling benchmark, a cluster's shared disk).
std::string default_urdf() {
  const std::filesystem::path built_in =
      std::filesystem::path(PABT_SOURCE_DIR) / "scenarios" / "robots" / "single_arm.urdf";
  return std::filesystem::exists(built_in) ? built_in.string() : "robots/single_arm.urdf";
}

int generate(const GenerateArgs& a) {
  generate::RearrangementOptions o;
  o.objects = a.objects;
  o.seed = a.seed;
  o.mover = !a.no_mover;
  o.row_length = a.row_length;
  o.urdf = a.urdf.empty() ? default_urdf() : a.urdf;
  const std::string yaml = generate::rearrangement_yaml(o);
  if (a.out.empty()) {
    std::cout << yaml;
    return kExitOk;
  }
  std::ofstream out = open_output(a.out, "scenario");
  out << yaml;
  if (!out.flush()) {
    std::cerr << "pabt generate: cannot write " << a.out << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace

void add_generate_command(CLI::App& app, int& exit_code) {
  CLI::App* gen = app.add_subcommand("generate", "Write generated scenario files");
  gen->require_subcommand(1);
  auto a = std::make_shared<GenerateArgs>();
  CLI::App* cmd = gen->add_subcommand(
      "rearrangement",
      "N cubes to carry into bins while a cleaning robot crosses the room (scaling study)");
  cmd->add_option("--objects,-n", a->objects, "Number of cubes N")
      ->required()
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--seed", a->seed,
                  "The file's seed: (start poses and the mover's speed are "
                  "random ranges drawn from it)")
      ->check(seed_value());
  cmd->add_flag("--no-mover", a->no_mover, "Leave the cleaning robot out");
  cmd->add_option("--row-length", a->row_length,
                  "Cubes per row and bin, the same at every N (default: a square grid, whose "
                  "rows grow with N)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--urdf", a->urdf,
                  "The robot's URDF as the file names it (default: this source tree's "
                  "scenarios/robots/single_arm.urdf, absolute)");
  cmd->add_option("--out,-o", a->out, "Write to this file instead of standard output");
  cmd->footer("Example: pabt generate rearrangement --objects 10 --seed 3 > rearrangement_10.yaml");
  cmd->callback([a, &exit_code] { exit_code = guarded([&] { return generate(*a); }); });
}

}  // namespace pabt::cli
