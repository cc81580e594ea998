// A small declarative command-line parser: every ildvs command gets --help, typed options with their defaults
// shown, and an error that names the bad argument (exit code 2) instead of a silent default.
//
//   ArgParser args("ildvs sim", "Closed-loop point-feature simulation.");
//   double duration = 10.0;
//   args.option("--duration", duration, "simulated seconds");
//   if (auto exit_code = args.parse(argc, argv)) return *exit_code;
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace ildvs::cli {

class ArgParser {
 public:
  ArgParser(std::string program, std::string summary);

  // --name VALUE options; the variable's value at registration is the default shown in --help.
  ArgParser& option(const std::string& name, double& value, const std::string& help);
  ArgParser& option(const std::string& name, int& value, const std::string& help);
  ArgParser& option(const std::string& name, std::int64_t& value, const std::string& help);
  ArgParser& option(const std::string& name, std::uint64_t& value, const std::string& help);
  ArgParser& option(const std::string& name, std::string& value, const std::string& help);
  // --name VALUE restricted to `choices`.
  ArgParser& choice(const std::string& name, std::string& value, std::vector<std::string> choices,
                    const std::string& help);
  // --name, no value.
  ArgParser& flag(const std::string& name, bool& value, const std::string& help);
  // Positional arguments, in order. A non-required one keeps its value when absent.
  ArgParser& positional(const std::string& name, std::string& value, const std::string& help,
                        bool required = true);
  // All remaining positional arguments (at least `min_count`).
  ArgParser& rest(const std::string& name, std::vector<std::string>& values, const std::string& help,
                  std::size_t min_count = 0);
  // Extra paragraph printed at the end of --help.
  ArgParser& epilog(std::string text);

  // Parses argv[1..argc). Returns nullopt to continue, or the exit code to return now: 0 after --help
  // (printed to stdout), 2 after an error (printed to stderr with the usage line).
  std::optional<int> parse(int argc, char** argv);
  std::optional<int> parse(const std::vector<std::string>& args);

  std::string usage() const;
  std::string help() const;

 private:
  struct Option {
    std::string name;
    std::string metavar;  // empty for flags
    std::string help;
    std::string default_text;
    std::function<std::optional<std::string>(const std::string&)> set;  // returns an error message
  };
  struct Positional {
    std::string name;
    std::string help;
    bool required;
    std::function<void(const std::string&)> set;
  };

  ArgParser& add(Option o);

  std::string program_;
  std::string summary_;
  std::string epilog_;
  std::vector<Option> options_;
  std::vector<Positional> positionals_;
  std::vector<std::string>* rest_ = nullptr;
  std::string rest_name_;
  std::string rest_help_;
  std::size_t rest_min_ = 0;
};

}  // namespace ildvs::cli
