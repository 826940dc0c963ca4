#pragma once
#include <map>
#include <string>
#include <vector>

namespace bidacl::cli {

// What the value of an option must be; the parser refuses anything else, naming the
// option, the value and the allowed range, before a command does any work.
struct Check {
  enum class Kind { Text, NonEmpty, Integer, Number };
  Kind kind = Kind::Text;
  double low = 0, high = 0;   // Integer, Number: the allowed range, inclusive
  bool lowExclusive = false;  // Number: low itself is not allowed (> 0)
};
// Any text (the default), text that is not empty, an integer in [low, high], a finite
// number in [low, high], a finite number > 0 (and ≤ high).
Check nonEmpty();
Check integer(double low, double high);
Check number(double low, double high);
Check positive(double high = 1e12);

// One option of a command: its name (without "--"), whether it takes a value, its
// default, its help line, what its value must be, the options it needs and those it
// excludes (by name), and whether it may be given more than once.
struct Option {
  std::string name;
  bool takesValue = true;
  std::string defaultValue;
  std::string help;
  Check check = {};
  std::vector<std::string> needs = {}, excludes = {};
  bool repeatable = false;
};

// Parsed `--name value` / `--name=value` / `--flag` arguments of one command, by CLI11
// from the option table: unknown options, missing values, values out of their range,
// options given twice that may be given once, and options without what they need or
// with what they exclude are refused (std::invalid_argument naming the option and
// value). Arguments not starting with "--" are refused unless the command takes
// positional ones.
class Args {
 public:
  Args(const std::string& command, const std::vector<Option>& options, const std::vector<std::string>& argv,
       bool takesPositional = false);
  bool declares(const std::string& name) const;
  bool has(const std::string& name) const;
  std::string get(const std::string& name) const;
  std::vector<std::string> getAll(const std::string& name) const;
  const std::vector<std::string>& positional() const { return positional_; }
  int getInt(const std::string& name) const;
  double getDouble(const std::string& name) const;
  bool flag(const std::string& name) const { return has(name); }

 private:
  const Option& option(const std::string& name) const;
  std::string command_;
  std::vector<Option> options_;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
};

// The help text of a command: usage line, summary and every option with its default.
std::string helpText(const std::string& command, const std::string& summary, const std::vector<Option>& options);

}  // namespace bidacl::cli
