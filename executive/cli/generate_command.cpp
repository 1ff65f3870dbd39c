#include <filesystem>
#include <fstream>
#include <iostream>

#include "executive/cli/commands.hpp"
#include "executive/cli/flag_checks.hpp"
#include "executive/generate/rearrangement_scenario.hpp"
#include "executive/generate/scene_families.hpp"
#include "executive/generate/scene_generator.hpp"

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

int write_text(const std::string& yaml, const std::string& out_path) {
  if (out_path.empty()) {
    std::cout << yaml;
    return kExitOk;
  }
  std::ofstream out = open_output(out_path, "scenario");
  out << yaml;
  if (!out.flush()) {
    std::cerr << "pabt generate: cannot write " << out_path << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

struct SceneArgs {
  std::string family;
  std::uint64_t seed = 1;
  std::string robot_dir;
  std::string out;
  bool list = false;
};

int generate_scene(const SceneArgs& a) {
  if (a.list) {
    for (const auto& f : generate::scene_families())
      std::cout << f.name << "\t" << f.summary << "\n";
    return kExitOk;
  }
  if (a.family.empty()) {
    std::cerr << "pabt generate scene: --family is required (--list-families lists them)\n";
    return kExitBadInput;
  }
  generate::SceneOptions o;
  o.family = a.family;
  o.seed = a.seed;
  if (a.robot_dir.empty()) {
    o.robot_dir = (std::filesystem::path(PABT_SOURCE_DIR) / "scenarios" / "robots").string();
    o.robot_dir_on_disk = o.robot_dir;
  } else {
    // The file names the folder as given: relative to where the file is saved.
    o.robot_dir = a.robot_dir;
    const std::filesystem::path given(a.robot_dir);
    const std::filesystem::path file_dir =
        a.out.empty() ? std::filesystem::path(".") : std::filesystem::path(a.out).parent_path();
    o.robot_dir_on_disk = given.is_absolute() ? given : file_dir / given;
  }
  std::string yaml;
  try {
    yaml = generate::scene_yaml_for(o);
  } catch (const std::invalid_argument& e) {
    std::cerr << "pabt generate scene: " << e.what() << "\n";
    return kExitBadInput;
  }
  return write_text(yaml, a.out);
}

int generate(const GenerateArgs& a) {
  generate::RearrangementOptions o;
  o.objects = a.objects;
  o.seed = a.seed;
  o.mover = !a.no_mover;
  o.row_length = a.row_length;
  o.urdf = a.urdf.empty() ? default_urdf() : a.urdf;
  return write_text(generate::rearrangement_yaml(o), a.out);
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

  auto sa = std::make_shared<SceneArgs>();
  CLI::App* scene = gen->add_subcommand(
      "scene",
      "A random but feasible scene of a family, with its expect: block and a comment saying "
      "why it is feasible (the population benchmark, docs/generated-scenes.md)");
  scene->add_option("--family,-f", sa->family, "The family (--list-families)");
  scene->add_option("--seed", sa->seed, "Draws the scene; also written as the file's seed:");
  scene->add_option("--robot-dir", sa->robot_dir,
                    "The folder of single_arm.urdf and dual_arm.urdf as the file names it, "
                    "absolute or relative to the output file (default: this source tree's "
                    "scenarios/robots, absolute)");
  scene->add_option("--out,-o", sa->out, "Write to this file instead of standard output");
  scene->add_flag("--list-families", sa->list, "List the families and what each draws");
  scene->footer("Example: pabt generate scene --family doorways --seed 4 -o doorways_4.yaml");
  scene->callback([sa, &exit_code] { exit_code = guarded([&] { return generate_scene(*sa); }); });
}

}  // namespace pabt::cli
