#include "video/cli/args.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace bidacl::cli {

Check nonEmpty() { return {Check::Kind::NonEmpty}; }
Check integer(double low, double high) { return {Check::Kind::Integer, low, high}; }
Check number(double low, double high) { return {Check::Kind::Number, low, high}; }
Check positive(double high) { return {Check::Kind::Number, 0, high, true}; }

namespace {

std::string numberText(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string rangeText(const Check& c) {
  if (c.kind == Check::Kind::Integer) return "an integer in [" + numberText(c.low) + ", " + numberText(c.high) + "]";
  if (c.lowExclusive) return "a finite number > " + numberText(c.low) + " and <= " + numberText(c.high);
  return "a finite number in [" + numberText(c.low) + ", " + numberText(c.high) + "]";
}

// "" when `value` passes the check, else what is wrong (CLI11 prefixes the option).
std::string problem(const Check& c, const std::string& value) {
  if (c.kind == Check::Kind::Text) return "";
  if (c.kind == Check::Kind::NonEmpty) return value.empty() ? "the value is empty" : "";
  char* end = nullptr;
  errno = 0;
  const double v = c.kind == Check::Kind::Integer ? static_cast<double>(std::strtoll(value.c_str(), &end, 10))
                                                  : std::strtod(value.c_str(), &end);
  const bool parsed = !value.empty() && *end == 0 && errno == 0 && std::isfinite(v);
  const bool inRange = parsed && (c.lowExclusive ? v > c.low : v >= c.low) && v <= c.high;
  return inRange ? "" : "got '" + value + "', expected " + rangeText(c);
}

void declare(CLI::App& app, const Option& o, std::vector<std::string>& values) {
  if (!o.takesValue) {
    app.add_flag("--" + o.name, o.help)->disable_flag_override();
    return;
  }
  const Check check = o.check;
  app.add_option("--" + o.name, values, o.help)
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->check(CLI::Validator([check](std::string& v) { return problem(check, v); }, rangeText(check)));
}

}  // namespace

Args::Args(const std::string& command, const std::vector<Option>& options, const std::vector<std::string>& argv,
           bool takesPositional)
    : command_(command), options_(options) {
  CLI::App app(command, command);
  app.set_help_flag();
  app.allow_extras();
  for (const auto& o : options_) declare(app, o, values_[o.name]);
  if (takesPositional) app.add_option("arguments", positional_);
  for (const auto& o : options_) {
    CLI::Option* self = app.get_option("--" + o.name);
    for (const auto& n : o.needs) self->needs(app.get_option("--" + option(n).name));
    for (const auto& n : o.excludes) self->excludes(app.get_option("--" + option(n).name));
  }
  // CLI11 takes the arguments last first.
  std::vector<std::string> reversed(argv.rbegin(), argv.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    throw std::invalid_argument(command_ + ": " + e.what());
  }
  // The first argument nothing took, in the order the user gave them.
  const std::vector<std::string> rest = app.remaining();
  for (const auto& a : argv) {
    if (std::find(rest.begin(), rest.end(), a) == rest.end()) continue;
    if (a.rfind("-", 0) == 0)
      throw std::invalid_argument(command_ + ": unknown option " + a.substr(0, a.find('=')) + " (see 'bidacl " + command_ +
                                  " --help')");
    throw std::invalid_argument(command_ + ": unexpected argument '" + a + "'");
  }
  for (const auto& o : options_) {
    auto& v = values_[o.name];
    if (!o.takesValue && app.count("--" + o.name) > 0) v = {""};
    if (v.size() > 1 && !o.repeatable)
      throw std::invalid_argument(command_ + ": --" + o.name + " is given " + std::to_string(v.size()) + " times ('" +
                                  v.front() + "' … '" + v.back() + "'); give it once");
  }
}

const Option& Args::option(const std::string& name) const {
  for (const auto& o : options_)
    if (o.name == name) return o;
  throw std::logic_error(command_ + ": the code asks for an option --" + name + " it does not declare");
}

bool Args::declares(const std::string& name) const {
  for (const auto& o : options_)
    if (o.name == name) return true;
  return false;
}

bool Args::has(const std::string& name) const {
  option(name);
  auto it = values_.find(name);
  return it != values_.end() && !it->second.empty();
}

std::string Args::get(const std::string& name) const {
  const Option& o = option(name);
  return has(name) ? values_.at(name).back() : o.defaultValue;
}

std::vector<std::string> Args::getAll(const std::string& name) const {
  option(name);
  return has(name) ? values_.at(name) : std::vector<std::string>{};
}

int Args::getInt(const std::string& name) const {
  const std::string v = get(name);
  try {
    size_t used = 0;
    int r = std::stoi(v, &used);
    if (used == v.size()) return r;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument(command_ + ": --" + name + " expects an integer, got '" + v + "'");
}

double Args::getDouble(const std::string& name) const {
  const std::string v = get(name);
  try {
    size_t used = 0;
    double r = std::stod(v, &used);
    if (used == v.size() && std::isfinite(r)) return r;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument(command_ + ": --" + name + " expects a finite number, got '" + v + "'");
}

std::string helpText(const std::string& command, const std::string& summary, const std::vector<Option>& options) {
  std::string s = "usage: bidacl " + command + (options.empty() ? "" : " [options]") + "\n\n" + summary + "\n";
  if (!options.empty()) s += "\noptions:\n";
  for (const auto& o : options) {
    std::string left = "  --" + o.name + (o.takesValue ? " VALUE" : "");
    if (left.size() < 28) left.resize(28, ' ');
    s += left + " " + o.help;
    if (o.takesValue && !o.defaultValue.empty()) s += " (default: " + o.defaultValue + ")";
    if (o.check.kind == Check::Kind::Integer || o.check.kind == Check::Kind::Number) s += " [" + rangeText(o.check) + "]";
    s += "\n";
  }
  return s;
}

}  // namespace bidacl::cli
