#include "app/cli/cli.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "engine/core/error.h"

namespace semdp::cli {

double ParseDouble(const std::string& text, const std::string& what, bool allow_nonfinite) {
  if (text.empty()) ThrowBadInput(what + ": empty number");
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE)
    ThrowBadInput(what + ": '" + text + "' is not a number");
  if (!allow_nonfinite && !std::isfinite(v)) ThrowBadInput(what + ": '" + text + "' is not finite");
  return v;
}

long long ParseInt(const std::string& text, const std::string& what) {
  if (text.empty()) ThrowBadInput(what + ": empty integer");
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (end != text.c_str() + text.size()) ThrowBadInput(what + ": '" + text + "' is not an integer");
  if (errno == ERANGE) ThrowBadInput(what + ": '" + text + "' is out of range");
  return v;
}

Command::Command(std::string name, std::string summary, std::vector<std::string> positionals,
                 std::vector<Option> options)
    : name_(std::move(name)),
      summary_(std::move(summary)),
      positionals_(std::move(positionals)),
      options_(std::move(options)) {}

const Option& Command::Find(const std::string& name) const {
  for (const Option& o : options_)
    if (o.name == name) return o;
  ThrowBadInput("semdp " + name_ + ": unknown option --" + name + " (see semdp " + name_ +
                " --help)");
}

bool Command::Parse(const std::vector<std::string>& args) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::printf("%s", Help().c_str());
      return false;
    }
    if (a.rfind("--", 0) == 0) {
      std::string key = a.substr(2), value;
      const size_t eq = key.find('=');
      const bool inline_value = eq != std::string::npos;
      if (inline_value) {
        value = key.substr(eq + 1);
        key = key.substr(0, eq);
      }
      const Option& o = Find(key);
      if (o.value_name.empty()) {
        if (inline_value) ThrowBadInput("semdp " + name_ + ": --" + key + " takes no value");
        value.assign(1, '1');  // flags are stored as "1"
      } else if (!inline_value) {
        if (i + 1 >= args.size())
          ThrowBadInput("semdp " + name_ + ": --" + key + " needs a value " + o.value_name);
        value = args[++i];
      }
      values_[key] = value;
    } else {
      positional_values_.push_back(a);
    }
  }
  if (positional_values_.size() != positionals_.size()) {
    std::string expected;
    for (const std::string& p : positionals_) expected += " " + p;
    ThrowBadInput("semdp " + name_ + ": expected" +
                  (expected.empty() ? " no arguments" : expected) + " (see semdp " + name_ +
                  " --help)");
  }
  return true;
}

std::string Command::Help() const {
  std::ostringstream h;
  h << "usage: semdp " << name_;
  for (const std::string& p : positionals_) h << " " << p;
  if (!options_.empty()) h << " [options]";
  h << "\n\n" << summary_ << "\n";
  if (!options_.empty()) h << "\noptions:\n";
  for (const Option& o : options_) {
    std::string left = "  --" + o.name + (o.value_name.empty() ? "" : " " + o.value_name);
    if (left.size() < 26)
      left.resize(26, ' ');
    else
      left += "\n" + std::string(26, ' ');
    h << left << o.help;
    if (!o.default_value.empty()) h << " (default " << o.default_value << ")";
    h << "\n";
  }
  h << "  --help                  show this help\n";
  return h.str();
}

bool Command::Defines(const std::string& name) const {
  for (const Option& o : options_)
    if (o.name == name) return true;
  return false;
}

bool Command::Has(const std::string& name) const {
  Find(name);
  return values_.count(name) > 0;
}

std::string Command::Get(const std::string& name) const {
  const Option& o = Find(name);
  auto it = values_.find(name);
  return it != values_.end() ? it->second : o.default_value;
}

long long Command::GetInt64(const std::string& name, long long min_value,
                            long long max_value) const {
  const long long v = ParseInt(Get(name), "--" + name);
  if (v < min_value || v > max_value)
    ThrowBadInput("--" + name + ": " + std::to_string(v) + " is outside " +
                  std::to_string(min_value) + ".." + std::to_string(max_value));
  return v;
}

int Command::GetInt(const std::string& name, int min_value, int max_value) const {
  return static_cast<int>(GetInt64(name, min_value, max_value));
}

double Command::GetDouble(const std::string& name) const {
  return ParseDouble(Get(name), "--" + name, false);
}

std::vector<double> Command::GetDoubles(const std::string& name) const {
  std::vector<double> out;
  const std::string text = Get(name);
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    out.push_back(ParseDouble(text.substr(start, comma - start), "--" + name, true));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

void ParseSize(const std::string& text, const std::string& what, int* width, int* height) {
  const size_t x = text.find('x');
  if (x == std::string::npos) ThrowBadInput(what + ": expected WxH, got '" + text + "'");
  const long long w = ParseInt(text.substr(0, x), what + " width");
  const long long h = ParseInt(text.substr(x + 1), what + " height");
  if (w < 16 || h < 16 || w > 8192 || h > 8192)
    ThrowBadInput(what + ": each side must be within 16..8192 pixels, got " + text);
  *width = static_cast<int>(w);
  *height = static_cast<int>(h);
}

}  // namespace semdp::cli
