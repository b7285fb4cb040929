// The apps' one command-line convention (CLI11): --help prints what the app does and every option
// with its default; exit status 0 success (and --help), 1 a usage or configuration error, 2 the app
// ran but its result missed the bar. Include from an app's main file only (CLI11 is heavy).
#pragma once

#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>
#include <string>

namespace cassie_irl {

// parses the command line; returns the exit status when the app must stop at once: 0 after
// --help, 1 after a usage error (printed as "[name] error: ... (see name --help)")
inline std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv, const std::string& name) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::cerr << "[" << name << "] error: " << e.what() << " (see " << name << " --help)\n";
    return 1;
  }
  return std::nullopt;
}

}  // namespace cassie_irl
