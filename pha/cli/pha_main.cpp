// `pha`: the PHA program tool. This file holds the table of subcommands (pha/cli/subcommand.h),
// dispatches on the first argument and turns exceptions into exit statuses (architecture.md §4).
#include "core/output_policy.h"
#include "pha/cli/subcommand.h"

#include <algorithm>
#include <exception>
#include <iostream>

using namespace hanim::pha::cli;

namespace {

/// Every subcommand, sorted by name (the order of `pha --help`).
const std::vector<Subcommand>& subcommands() {
  static const std::vector<Subcommand> table = {analyzeSubcommand(), bakeSubcommand(), checkSubcommand(),
                                                timelineSubcommand()};
  return table;
}

const Subcommand* findSubcommand(const std::string& name) {
  for (const Subcommand& c : subcommands())
    if (c.name == name) return &c;
  return nullptr;
}

void usage(std::ostream& os) {
  os << "usage: pha COMMAND [OPTIONS]\n\n"
        "Links and plays PHA programs (procedural humanoid animation).\n\ncommands:\n";
  for (const Subcommand& c : subcommands()) {
    std::string head = "  " + c.name;
    head.resize(std::max<size_t>(head.size() + 1, 12), ' ');
    os << head << c.summary << "\n";
  }
  os << "\n'pha COMMAND --help' shows the options of a command. Exit status: 0 success, 1 the input has\n"
        "problems, 2 usage error or unreadable file.\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    usage(std::cerr);
    return 2;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    usage(std::cout);
    return 0;
  }
  if (args[0] == "--version") {
    std::cout << hanim::versionLine("pha") << "\n";
    return 0;
  }
  const Subcommand* command = findSubcommand(args[0]);
  if (!command) {
    std::cerr << "pha: unknown command '" << args[0] << "'\n";
    usage(std::cerr);
    return 2;
  }
  args.erase(args.begin());
  // --help and --version anywhere: the rest of the line must still be options the command knows.
  std::vector<std::string> rest;
  bool help = false, version = false;
  for (const std::string& a : args) {
    if (a == "--help" || a == "-h")
      help = true;
    else if (a == "--version")
      version = true;
    else
      rest.push_back(a);
  }
  if (help || version) {
    try {
      command->options().parse(rest);
    } catch (const UsageError& e) {
      std::cerr << "pha " << command->name << ": " << e.what() << "\nusage: pha " << command->name << " "
                << command->usage << "\n";
      return 2;
    }
    if (help)
      std::cout << "usage: pha " << command->name << " " << command->usage << "\n\n"
                << command->summary << "\n\n"
                << command->options().help();
    else
      std::cout << hanim::versionLine("pha") << "\n";
    return 0;
  }
  try {
    return command->run(args);
  } catch (const UsageError& e) {
    std::cerr << "pha " << command->name << ": " << e.what() << "\nusage: pha " << command->name << " "
              << command->usage << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "pha " << command->name << ": out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "pha " << command->name << ": error: " << e.what() << "\n";
    return 1;
  }
}
