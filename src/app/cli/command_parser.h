#pragma once
// The one command-line parser of every vfcview command (CLI11 underneath), so that all of them
// read arguments the same way: `--opt value` and `--opt=value` (`-o value`, `-o=value` and
// `-ovalue` for a short one), `--` ends the options, an unknown
// option is "unknown option '--x'" wherever it stands, a missing value is "--x needs a value",
// and a bad value is checked as soon as it is read, in command-line order, with one line naming
// the option. Errors go to stderr as "vfcview: ..." or "vfcview SUBCOMMAND: ...", exit code 2.

#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace CLI {
class App;
}

namespace vfc::cli {

inline constexpr std::string_view kProgramName = "vfcview";

// Takes an option's value (the option named as the command line spells it, for the message);
// returns an error line for a bad value. See option_values.h for the shared kinds of value.
using Setter =
    std::function<std::optional<std::string>(std::string_view option, const std::string& value)>;

struct ParseResult {
    bool help = false;                 // -h/--help was given: print the usage, exit 0
    std::optional<std::string> error;  // a usage error: one line, exit 2
};

class CommandParser {
public:
    // With a `usage`, -h/--help ask for it; without, the caller handles help itself.
    explicit CommandParser(std::string usage = {});
    ~CommandParser();
    CommandParser(const CommandParser&) = delete;
    CommandParser& operator=(const CommandParser&) = delete;

    // `names`: "--frames" or "-o,--output". An option takes one value: given twice, it is a usage
    // error ("--output is given twice; it takes one value"), not a silent choice of one of them.
    void option(const std::string& names, Setter set);
    void option(const std::string& names, std::string& target);  // any text but the empty one
    // An option that may be given more than once: `set` is called once per occurrence, in order,
    // and collects the values (the capture's --culler and --occlusion).
    void repeatableOption(const std::string& names, Setter set);
    // A flag takes no value; each occurrence calls `set`.
    void flag(const std::string& names, std::function<void()> set);
    void flag(const std::string& names, bool& target);  // sets true
    // A flag and its opposite (--depth-seed, --no-depth-seed): `set(true)` or `set(false)`;
    // giving both is a usage error, not a silent win of the last one.
    void flagPair(const std::string& on, const std::string& off, std::function<void(bool)> set);
    // Options of another mode of the same command (the capture's --output given to the viewer):
    // each is refused with "NAME WHERE" (e.g. "--output is the headless capture's (add
    // --headless)") rather than as unknown. `flags` take no value, `options` one.
    void otherModes(std::initializer_list<const char*> flags, std::initializer_list<const char*> options,
                    const std::string& where);
    // The positional arguments, in order: each takes one value; a surplus one is an error.
    void positional(const std::string& name, Setter set);
    void positional(const std::string& name, std::string& target);  // not empty

    // Arguments this parser does not know are left alone instead of being errors (the top level
    // picks a mode with the few flags it knows; the mode's parser then reads everything).
    void allowOthers();

    // Parses `args` (what follows the command's name).
    [[nodiscard]] ParseResult parse(std::span<const std::string_view> args);

    [[nodiscard]] const std::string& usage() const { return usage_; }

private:
    void addOption(const std::string& names, Setter set, bool repeatable);

    std::unique_ptr<CLI::App> app_;
    std::string usage_;
    // Per single-value option (by the name messages use), how often this parse has read it.
    std::map<std::string, int> occurrences_;
    std::vector<std::shared_ptr<int>> flagPairStates_;  // per flagPair, the one given first
};

// Prints "COMMAND: MESSAGE" on stderr and returns 2 (bad input). COMMAND: "vfcview" or
// "vfcview bench", see commandName().
int fail(std::string_view command, std::string_view message);
// Prints each of `warnings` as "COMMAND: warning: WARNING" on stderr, one line each (oneLine).
void warn(std::string_view command, std::span<const std::string> warnings);
// `message` as one line of text: control characters (a newline or a NUL in a file name, a URI or
// an option's value that a message quotes), bytes that are not UTF-8 (a binary file's header
// quoted) and the Unicode controls a terminal acts on (C1, line separators, bidirectional
// overrides) written as \n, \r, \t or \xNN per byte, and a message longer than `maxBytes` cut
// there with a count of what was left out (a message quoting a 2 MB line). fail() and every error
// or warning the commands print go through it, so that a message is always one readable line.
inline constexpr size_t kMaxMessageBytes = 1000;
[[nodiscard]] std::string oneLine(std::string_view message, size_t maxBytes = kMaxMessageBytes);
// A usage error: "COMMAND: MESSAGE (try COMMAND --help)", returns 2.
int usageError(std::string_view command, std::string_view message);
// "vfcview" for the top level (empty subcommand), else "vfcview SUBCOMMAND".
[[nodiscard]] std::string commandName(std::string_view subcommand = {});

// What a command does with a parse result: nothing (null: go on), or print the usage (returns 0)
// or the usage error (returns 2).
[[nodiscard]] std::optional<int> finishParse(const ParseResult& result, std::string_view command,
                                             std::string_view usage);

}  // namespace vfc::cli
