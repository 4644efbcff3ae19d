// The command lines of the suite: each tool describes its options in one table, one parser reads
// every command line, and `--help` is generated from the same table, so a tool accepts exactly
// the options its help lists (architecture.md §4). Options sharing a meaning across tools come
// from shared tables (pha/play_options.h for everything that plays a program).
//
//   OptionTable t;
//   t.flag("--force", "replace existing outputs", [&] { force = true; });
//   t.value("-o", "DIR", "output folder (default .)", [&](const std::string& v) { out = v; });
//   std::vector<std::string> files = t.parse(args);  // throws UsageError
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace hanim::cli {

/// A bad command line: the tool prints it with its usage and exits with status 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Option {
  std::string name;                  ///< "--weight", or a short form such as "-o"
  std::vector<std::string> aliases;  ///< other accepted spellings ("--output" for "-o")
  std::string value;                 ///< the value's placeholder ("F", "1|2|3"); "" = a flag
  std::string help;                  ///< what it does, with its default
  bool repeatable = false;           ///< may be given more than once
  /// Takes the value ("" for a flag); throws UsageError for a bad one.
  std::function<void(const std::string& value)> apply;
};

class OptionTable {
 public:
  /// Starts a group of options with a heading in --help ("" = no heading).
  OptionTable& group(std::string heading);
  OptionTable& add(Option option);
  OptionTable& flag(std::string name, std::string help, std::function<void()> apply);
  OptionTable& value(std::string name, std::string placeholder, std::string help,
                     std::function<void(const std::string&)> apply, bool repeatable = false);

  /// Reads `args` in order: options (`--name VALUE` or `--name=VALUE`; flags take no value) are
  /// applied, everything else is returned as positional arguments, in order; after `--` every
  /// argument is positional. Throws UsageError: an unknown option (with the nearest known one),
  /// a missing value, a value given to a flag, a non-repeatable option given twice, or what an
  /// option's apply throws.
  std::vector<std::string> parse(const std::vector<std::string>& args) const;

  /// The options, one per line ("  --name VALUE   help"), in groups, as `--help` prints them.
  std::string help() const;
  /// Every accepted spelling, in table order.
  std::vector<std::string> spellings() const;

 private:
  struct Entry {
    Option option;
    std::string group;
  };
  std::vector<Entry> entries_;
  std::string group_;
  const Entry* find(const std::string& name) const;
};

/// A whole number in [lo, hi]; throws UsageError naming `option` otherwise.
long long parseInteger(const std::string& option, const std::string& text, long long lo, long long hi);
/// A finite number in [lo, hi]; throws UsageError naming `option` otherwise.
double parseNumber(const std::string& option, const std::string& text, double lo, double hi);

}  // namespace hanim::cli
