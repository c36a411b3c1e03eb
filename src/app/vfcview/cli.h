#pragma once
// Command-line front end: options table, --help, --version, --list-cullers,
// --list-culler-configs and the subcommands.
// Exit codes: 0 ok, 1 a check failed, 2 bad input or usage (one line on stderr naming the reason).

namespace vfc {

int runCli(int argc, char** argv);

}  // namespace vfc
