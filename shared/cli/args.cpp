#include "cli/args.hpp"

#include <charconv>
#include <iostream>
#include <sstream>

#include "text/finite_number.hpp"

namespace ildvs::cli {
namespace {

template <typename Int>
std::optional<std::string> parse_integer(const std::string& text, Int& out) {
  Int v{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return "expects an integer, got '" + text + "'";
  out = v;
  return std::nullopt;
}

std::string format_double(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

ArgParser::ArgParser(std::string program, std::string summary)
    : program_(std::move(program)), summary_(std::move(summary)) {}

ArgParser& ArgParser::add(Option o) {
  options_.push_back(std::move(o));
  return *this;
}

ArgParser& ArgParser::option(const std::string& name, double& value, const std::string& help) {
  return add(
      {name, "X", help, format_double(value), [&value](const std::string& t) -> std::optional<std::string> {
         const std::optional<double> v = text::finite_number(t);
         if (!v) return "expects a finite number, got '" + t + "'";
         value = *v;
         return std::nullopt;
       }});
}

ArgParser& ArgParser::option(const std::string& name, int& value, const std::string& help) {
  return add({name, "N", help, std::to_string(value),
              [&value](const std::string& t) { return parse_integer(t, value); }});
}

ArgParser& ArgParser::option(const std::string& name, std::int64_t& value, const std::string& help) {
  return add({name, "N", help, std::to_string(value),
              [&value](const std::string& t) { return parse_integer(t, value); }});
}

ArgParser& ArgParser::option(const std::string& name, std::uint64_t& value, const std::string& help) {
  return add({name, "N", help, std::to_string(value),
              [&value](const std::string& t) { return parse_integer(t, value); }});
}

ArgParser& ArgParser::option(const std::string& name, std::string& value, const std::string& help) {
  return add({name, "S", help, value.empty() ? "" : "'" + value + "'",
              [&value](const std::string& t) -> std::optional<std::string> {
                value = t;
                return std::nullopt;
              }});
}

ArgParser& ArgParser::choice(const std::string& name, std::string& value, std::vector<std::string> choices,
                             const std::string& help) {
  std::string list;
  for (const auto& c : choices)
    list += (list.empty() ? "" : "|") + c;
  return add(
      {name, list, help, value, [&value, choices, list](const std::string& t) -> std::optional<std::string> {
         for (const auto& c : choices) {
           if (c == t) {
             value = t;
             return std::nullopt;
           }
         }
         return "expects one of " + list + ", got '" + t + "'";
       }});
}

ArgParser& ArgParser::flag(const std::string& name, bool& value, const std::string& help) {
  return add({name, "", help, "", [&value](const std::string&) -> std::optional<std::string> {
                value = true;
                return std::nullopt;
              }});
}

ArgParser& ArgParser::positional(const std::string& name, std::string& value, const std::string& help,
                                 bool required) {
  positionals_.push_back({name, help, required, [&value](const std::string& t) { value = t; }});
  return *this;
}

ArgParser& ArgParser::rest(const std::string& name, std::vector<std::string>& values, const std::string& help,
                           std::size_t min_count) {
  rest_ = &values;
  rest_name_ = name;
  rest_help_ = help;
  rest_min_ = min_count;
  return *this;
}

ArgParser& ArgParser::epilog(std::string text) {
  epilog_ = std::move(text);
  return *this;
}

std::string ArgParser::usage() const {
  std::string u = "usage: " + program_ + " [options]";
  for (const auto& p : positionals_)
    u += p.required ? " " + p.name : " [" + p.name + "]";
  if (rest_) u += rest_min_ > 0 ? " " + rest_name_ + "..." : " [" + rest_name_ + "...]";
  return u;
}

std::string ArgParser::help() const {
  std::ostringstream s;
  s << usage() << "\n\n" << summary_ << "\n";
  if (!positionals_.empty() || rest_) {
    s << "\narguments:\n";
    for (const auto& p : positionals_)
      s << "  " << p.name << "\n      " << p.help << "\n";
    if (rest_) s << "  " << rest_name_ << "...\n      " << rest_help_ << "\n";
  }
  s << "\noptions:\n  -h, --help\n      show this help and exit\n";
  for (const auto& o : options_) {
    s << "  " << o.name << (o.metavar.empty() ? "" : " " + o.metavar) << "\n      " << o.help;
    // A help text that states its own default (say "the config's") is not contradicted by the sentinel.
    if (!o.default_text.empty() && o.help.find("(default:") == std::string::npos)
      s << " (default: " << o.default_text << ")";
    s << "\n";
  }
  if (!epilog_.empty()) s << "\n" << epilog_ << "\n";
  return s.str();
}

std::optional<int> ArgParser::parse(int argc, char** argv) {
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i)
    args.emplace_back(argv[i]);
  return parse(args);
}

std::optional<int> ArgParser::parse(const std::vector<std::string>& args) {
  auto fail = [this](const std::string& message) {
    std::cerr << program_ << ": " << message << "\n" << usage() << "\n(see --help)\n";
    return std::optional<int>(2);
  };
  std::size_t next_positional = 0;
  bool only_positionals = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (!only_positionals && (a == "-h" || a == "--help")) {
      std::cout << help();
      return 0;
    }
    if (!only_positionals && a == "--") {
      only_positionals = true;
      continue;
    }
    if (!only_positionals && a.size() > 1 && a[0] == '-' &&
        !(std::isdigit(static_cast<unsigned char>(a[1])))) {
      std::string name = a;
      std::optional<std::string> inline_value;
      if (const auto eq = a.find('='); eq != std::string::npos) {
        name = a.substr(0, eq);
        inline_value = a.substr(eq + 1);
      }
      const Option* opt = nullptr;
      for (const auto& o : options_) {
        if (o.name == name) opt = &o;
      }
      if (!opt) return fail("unknown option '" + name + "'");
      std::string value;
      if (!opt->metavar.empty()) {
        if (inline_value) {
          value = *inline_value;
        } else if (i + 1 < args.size()) {
          value = args[++i];
        } else {
          return fail("option " + name + " needs a value (" + opt->metavar + ")");
        }
      } else if (inline_value) {
        return fail("option " + name + " takes no value");
      }
      if (auto err = opt->set(value)) return fail("option " + name + " " + *err);
      continue;
    }
    if (next_positional < positionals_.size()) {
      positionals_[next_positional++].set(a);
    } else if (rest_) {
      rest_->push_back(a);
    } else {
      return fail("unexpected argument '" + a + "'");
    }
  }
  for (std::size_t i = next_positional; i < positionals_.size(); ++i) {
    if (positionals_[i].required) return fail("missing argument " + positionals_[i].name);
  }
  if (rest_ && rest_->size() < rest_min_)
    return fail("needs at least " + std::to_string(rest_min_) + " " + rest_name_);
  return std::nullopt;
}

}  // namespace ildvs::cli
