#include "executive/cli/flag_checks.hpp"

#include "executive/edit_distance.hpp"
#include "executive/yaml_scalars.hpp"

namespace pabt::cli {

void add_domain_plugin_option(CLI::App& cmd, std::vector<std::string>& paths) {
  cmd.add_option("--domain-plugin", paths,
                 "Load the domains of this plugin library before the scenarios, which name them "
                 "with domain: (docs/writing-a-domain.md); repeatable")
      ->type_name("PATH");
}

std::string shown(const std::string& text) {
  constexpr std::size_t kMax = 40;
  std::string out;
  for (const char c : text.substr(0, kMax))
    out += (c == '\0' ? std::string("\\0") : std::string(1, c));
  return "'" + out + (text.size() > kMax ? "...'" : "'");
}

CLI::Validator positive_up_to(double max) {
  const std::string range = "a number in (0, " + executive::format_number(max) + "]";
  return CLI::Validator(
      [max, range](std::string& text) -> std::string {
        const auto v = executive::parse_real(text);
        if (!v || !(*v > 0.0 && *v <= max)) return "expected " + range + ", got " + shown(text);
        return {};
      },
      "(0," + executive::format_number(max) + "]", "POSITIVE");
}

CLI::Validator number_in(double min, double max) {
  const std::string bounds =
      "[" + executive::format_number(min) + ", " + executive::format_number(max) + "]";
  return CLI::Validator(
      [min, max, bounds](std::string& text) -> std::string {
        const auto v = executive::parse_real(text);
        if (!v || !(*v >= min && *v <= max)) {
          return "expected a number in " + bounds + ", got " + shown(text);
        }
        return {};
      },
      bounds, "NUMBER");
}

CLI::Validator integer_in(std::int64_t min, std::int64_t max) {
  const std::string range =
      "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        const auto v = executive::parse_integer(text);
        if (!v || *v < min || *v > max) return "expected " + range + ", got " + shown(text);
        return {};
      },
      "[" + std::to_string(min) + "," + std::to_string(max) + "]", "INTEGER");
}

void add_max_children_option(CLI::App& cmd, std::size_t& max_children) {
  cmd.add_option("--max-children", max_children,
                 "Fold the children of a wider node in the drawn tree into '… N more' boxes "
                 "(the running and failed ones stay; 0: never fold)")
      ->check(integer_in(0, 100000))
      ->default_str(std::to_string(max_children));
}

void add_fold_finished_option(CLI::App& cmd, bool& fold_finished) {
  cmd.add_flag_callback(
      "--no-fold-finished", [&fold_finished] { fold_finished = false; },
      "Draw every node of a finished subtree (by default a subtree whose root succeeded and none "
      "of whose nodes runs or failed is one box '✓ NAME — N nodes')");
}

CLI::Validator seed_value() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (!executive::parse_unsigned(text))
          return "expected an integer in [0, 18446744073709551615], got " + shown(text);
        return {};
      },
      "[0,2^64-1]", "SEED");
}

std::optional<std::string> unknown_subcommand(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return std::nullopt;
  const std::string word = argv[1];
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (sub->check_name(word)) return std::nullopt;
    names.push_back(sub->get_name());
  }
  std::string message = "pabt: unknown command " + shown(word);
  if (const auto near = executive::closest_match(word, names))
    message += " (did you mean '" + *near + "'?)";
  message += "; the commands are";
  for (std::size_t i = 0; i < names.size(); ++i)
    message += (i == 0 ? " " : ", ") + names[i];
  return message + " (pabt --help)";
}

}  // namespace pabt::cli
