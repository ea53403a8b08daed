#include "incontact/app/args.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>

#include "incontact/host/options.hpp"

namespace incontact::app {

std::string help_text(const std::vector<HelpSection>& sections) {
  std::string s;
  for (const HelpSection& h : sections) s += std::string(h.title) + "\n" + host::options_usage(*h.table);
  return s;
}

std::string usage_of(const Command& cmd) { return std::string(cmd.usage) + (cmd.help ? cmd.help() : ""); }

int usage_error(const Command& cmd, const std::string& message) {
  std::fprintf(stderr, "incontact %s: %s\n%s", cmd.name, message.c_str(), usage_of(cmd).c_str());
  return kExitUsage;
}

bool Args::parse(const Command& cmd, int argc, char** argv, const std::vector<OptionSpec>& specs) {
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(usage_of(cmd).c_str(), stdout);
      help_ = true;
      return true;
    }
    if (arg.rfind("--", 0) != 0) {
      usage_error(cmd, "unexpected argument '" + arg + "'");
      return false;
    }
    std::string name = arg.substr(2);
    std::string inline_value;
    bool has_inline = false;
    if (auto eq = name.find('='); eq != std::string::npos) {
      inline_value = name.substr(eq + 1);
      name = name.substr(0, eq);
      has_inline = true;
    }
    const OptionSpec* spec = nullptr;
    for (const auto& s : specs) {
      if (name == s.name) spec = &s;
    }
    if (!spec) {
      usage_error(cmd, "unknown option '--" + name + "'");
      return false;
    }
    if (has(name) && !spec->repeatable) {
      usage_error(cmd, "option '--" + name + "' given twice");
      return false;
    }
    std::vector<std::string> vals;
    if (spec->takes_value) {
      if (has_inline) {
        vals.push_back(inline_value);
      } else {
        while (i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0) {
          vals.emplace_back(argv[++i]);
          if (!spec->repeatable) break;
        }
      }
      if (vals.empty()) {
        usage_error(cmd, "option '--" + name + "' needs a value");
        return false;
      }
    } else if (has_inline) {
      usage_error(cmd, "option '--" + name + "' takes no value");
      return false;
    }
    bool merged = false;
    for (auto& o : options_) {
      if (o.first == name) {
        o.second.insert(o.second.end(), vals.begin(), vals.end());
        merged = true;
      }
    }
    if (!merged) options_.emplace_back(name, vals);
  }
  return true;
}

bool Args::has(const std::string& name) const {
  for (const auto& o : options_) {
    if (o.first == name) return true;
  }
  return false;
}

std::string Args::get(const std::string& name, const std::string& fallback) const {
  for (const auto& o : options_) {
    if (o.first == name && !o.second.empty()) return o.second.front();
  }
  return fallback;
}

std::vector<std::string> Args::values(const std::string& name) const {
  for (const auto& o : options_) {
    if (o.first == name) return o.second;
  }
  return {};
}

bool Args::get_double(const Command& cmd, const std::string& name, double fallback,
                      double& out) const {
  out = fallback;
  if (!has(name)) return true;
  const std::string v = get(name);
  char* end = nullptr;
  errno = 0;
  out = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || errno != 0) {
    usage_error(cmd, "option '--" + name + "': '" + v + "' is not a number");
    return false;
  }
  return true;
}

bool Args::get_int(const Command& cmd, const std::string& name, long fallback, long& out) const {
  out = fallback;
  if (!has(name)) return true;
  const std::string v = get(name);
  char* end = nullptr;
  errno = 0;
  out = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || errno != 0) {
    usage_error(cmd, "option '--" + name + "': '" + v + "' is not an integer");
    return false;
  }
  return true;
}

namespace {

const host::OptionInfo& row(const std::vector<host::OptionInfo>& table, const std::string& name) {
  for (const host::OptionInfo& o : table) {
    if (name == o.name) return o;
  }
  std::fprintf(stderr, "incontact: no option row '%s'\n", name.c_str());
  std::abort();  // a programming error: the caller names a row its own table lacks
}

}  // namespace

// The value given, else the row's default, read as the untabled getters read a value.
bool Args::get_double(const Command& cmd, const std::vector<host::OptionInfo>& table, const std::string& name,
                      double& out) const {
  std::string error;
  return host::parse_number(get(table, name), "option '--" + name + "'", out, error) || usage_error(cmd, error) == 0;
}

bool Args::get_int(const Command& cmd, const std::vector<host::OptionInfo>& table, const std::string& name,
                   long& out) const {
  std::string error;
  return host::parse_integer(get(table, name), "option '--" + name + "'", out, error) || usage_error(cmd, error) == 0;
}

std::string Args::get(const std::vector<host::OptionInfo>& table, const std::string& name) const {
  return get(name, row(table, name).fallback);
}

bool Args::require(const Command& cmd, const std::string& name) const {
  if (has(name)) return true;
  usage_error(cmd, "missing required option '--" + name + "'");
  return false;
}

void add_option_specs(std::vector<OptionSpec>& specs, const std::vector<host::OptionInfo>& table) {
  for (const host::OptionInfo& o : table) specs.push_back({o.name, o.takes_value, o.repeatable});
}

void add_skill_option_specs(std::vector<OptionSpec>& specs) { add_option_specs(specs, host::skill_options()); }

bool read_skill_options(const Command& cmd, const Args& args, SkillOptions& options) {
  std::string error;
  for (const host::OptionInfo& o : host::skill_options()) {
    if (args.has(o.name) && !host::set_skill_option(options, o.name, args.get(o.name), std::string("--") + o.name, error)) {
      usage_error(cmd, error);
      return false;
    }
  }
  return true;
}

}  // namespace incontact::app
