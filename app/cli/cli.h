// A small command-line parser: each command declares its positionals and options with help
// text, so `semdp COMMAND --help` is generated from the same table that parsing uses.
// Numbers are parsed strictly: "1.5x", "" or an out-of-range value is a bad-input error.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace semdp::cli {

struct Option {
  std::string name;        // without dashes: "seed"
  std::string value_name;  // "S"; empty for a flag
  std::string help;
  std::string default_value;  // shown in help; empty for none
};

class Command {
 public:
  Command(std::string name, std::string summary, std::vector<std::string> positionals,
          std::vector<Option> options);

  // Returns false if --help was asked (the help is then printed). Throws semdp::Error.
  bool Parse(const std::vector<std::string>& args);
  std::string Help() const;

  const std::string& Positional(size_t i) const { return positional_values_.at(i); }
  bool Has(const std::string& name) const;
  bool Defines(const std::string& name) const;     // the command has an option of this name
  std::string Get(const std::string& name) const;  // value or declared default
  // Integers within [min_value, max_value]; outside it is a bad-input error that names both.
  int GetInt(const std::string& name, int min_value, int max_value = 2147483647) const;
  long long GetInt64(const std::string& name, long long min_value,
                     long long max_value = 9223372036854775807LL) const;
  double GetDouble(const std::string& name) const;                // finite
  std::vector<double> GetDoubles(const std::string& name) const;  // comma-separated, may be NaN

  const std::string& name() const { return name_; }
  const std::string& summary() const { return summary_; }

 private:
  const Option& Find(const std::string& name) const;
  std::string name_, summary_;
  std::vector<std::string> positionals_;
  std::vector<Option> options_;
  std::vector<std::string> positional_values_;
  std::map<std::string, std::string> values_;
};

// Strict parsers used by Command; exposed for reuse. `what` names the value in errors.
double ParseDouble(const std::string& text, const std::string& what, bool allow_nonfinite);
long long ParseInt(const std::string& text, const std::string& what);
// "WxH" in pixels, each side within 16..8192.
void ParseSize(const std::string& text, const std::string& what, int* width, int* height);

}  // namespace semdp::cli
