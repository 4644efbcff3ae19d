#include "core/cli_options.h"

#include "core/edit_distance.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

namespace hanim::cli {

OptionTable& OptionTable::group(std::string heading) {
  group_ = std::move(heading);
  return *this;
}

OptionTable& OptionTable::add(Option option) {
  for (const std::string& s : [&] {
         std::vector<std::string> v{option.name};
         v.insert(v.end(), option.aliases.begin(), option.aliases.end());
         return v;
       }())
    if (find(s)) throw std::logic_error("option " + s + " is in the table twice");
  entries_.push_back({std::move(option), group_});
  return *this;
}

OptionTable& OptionTable::flag(std::string name, std::string help, std::function<void()> apply) {
  return add({std::move(name), {}, "", std::move(help), false, [apply](const std::string&) { apply(); }});
}

OptionTable& OptionTable::value(std::string name, std::string placeholder, std::string help,
                                std::function<void(const std::string&)> apply, bool repeatable) {
  return add({std::move(name), {}, std::move(placeholder), std::move(help), repeatable, std::move(apply)});
}

const OptionTable::Entry* OptionTable::find(const std::string& name) const {
  for (const Entry& e : entries_) {
    if (e.option.name == name) return &e;
    for (const std::string& a : e.option.aliases)
      if (a == name) return &e;
  }
  return nullptr;
}

std::vector<std::string> OptionTable::parse(const std::vector<std::string>& args) const {
  std::vector<std::string> positional;
  std::map<const Entry*, int> seen;
  bool optionsDone = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (optionsDone || a.size() < 2 || a[0] != '-') {
      positional.push_back(a);
      continue;
    }
    if (a == "--") {
      optionsDone = true;
      continue;
    }
    std::string name = a, value;
    bool inlineValue = false;
    if (const size_t eq = a.find('='); a.rfind("--", 0) == 0 && eq != std::string::npos) {
      name = a.substr(0, eq);
      value = a.substr(eq + 1);
      inlineValue = true;
    }
    const Entry* e = find(name);
    if (!e) {
      std::string best;
      size_t bestD = 3;
      for (const std::string& s : spellings())
        if (const size_t d = editDistance(name, s, bestD - 1); d < bestD) bestD = d, best = s;
      throw UsageError("unknown option '" + name + "'" + (best.empty() ? "" : "; did you mean '" + best + "'?"));
    }
    if (e->option.value.empty()) {
      if (inlineValue) throw UsageError("option " + name + " takes no value");
    } else if (!inlineValue) {
      if (i + 1 >= args.size()) throw UsageError("option " + name + " needs a value (" + e->option.value + ")");
      value = args[++i];
    }
    if (++seen[e] > 1 && !e->option.repeatable) throw UsageError("option " + e->option.name + " is given twice");
    e->option.apply(value);
  }
  return positional;
}

std::string OptionTable::help() const {
  size_t width = 0;
  const auto head = [](const Option& o) {
    std::string h = o.name;
    for (const std::string& a : o.aliases) h += ", " + a;
    if (!o.value.empty()) h += " " + o.value;
    return h;
  };
  for (const Entry& e : entries_) width = std::max(width, head(e.option).size());
  width = std::min<size_t>(width, 28);
  std::string out, group = "\x01";
  for (const Entry& e : entries_) {
    if (e.group != group) {
      group = e.group;
      if (!group.empty()) out += (out.empty() ? "" : "\n") + group + ":\n";
    }
    std::string h = "  " + head(e.option);
    if (h.size() < width + 4)
      h.resize(width + 4, ' ');
    else
      h += "\n" + std::string(width + 4, ' ');
    out += h + e.option.help + "\n";
  }
  return out;
}

std::vector<std::string> OptionTable::spellings() const {
  std::vector<std::string> v;
  for (const Entry& e : entries_) {
    v.push_back(e.option.name);
    v.insert(v.end(), e.option.aliases.begin(), e.option.aliases.end());
  }
  return v;
}

long long parseInteger(const std::string& option, const std::string& text, long long lo, long long hi) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || end == text.c_str() || *end || errno == ERANGE || v < lo || v > hi)
    throw UsageError(option + " needs a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
                     ", not '" + text + "'");
  return v;
}

double parseNumber(const std::string& option, const std::string& text, double lo, double hi) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || *end || !std::isfinite(v) || v < lo || v > hi) {
    char range[96];
    std::snprintf(range, sizeof range, "%g to %g", lo, hi);
    throw UsageError(option + " needs a number from " + std::string(range) + ", not '" + text + "'");
  }
  return v;
}

}  // namespace hanim::cli
