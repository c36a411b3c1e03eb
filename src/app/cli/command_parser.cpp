#include "app/cli/command_parser.h"

#include <algorithm>

#include "app/cli/option_values.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <vector>

namespace vfc::cli {
namespace {

// The name an option is called by in messages: its long name ("--output" of "-o,--output").
std::string displayName(const std::string& names) {
    std::string shortName;
    size_t start = 0;
    while (start <= names.size()) {
        const size_t comma = std::min(names.find(',', start), names.size());
        const std::string name = names.substr(start, comma - start);
        if (name.starts_with("--")) return name;
        if (shortName.empty()) shortName = name;
        start = comma + 1;
    }
    return shortName;
}

// A Setter as CLI11 calls it: a bad value stops the parse with the Setter's line.
std::function<void(const std::string&)> throwing(const std::string& names, Setter set) {
    return [name = displayName(names), set = std::move(set)](const std::string& value) {
        if (auto error = set(name, value)) throw CLI::ValidationError(*error);
    };
}

// The first argument CLI11 could not place: an option it does not know (before `--`), or a
// positional beyond the last one the command takes.
std::optional<std::string> unexpectedArgument(const std::vector<std::string>& leftOver) {
    bool optionsEnded = false;
    for (const std::string& a : leftOver) {
        if (a == "--" && !optionsEnded) {
            optionsEnded = true;
            continue;
        }
        // CLI11 reads "-5" as a value, not an option (unless a command had an option -5).
        const bool option =
            !optionsEnded && a.size() > 1 && a[0] == '-' && !(a[1] >= '0' && a[1] <= '9');
        if (option) return "unknown option '" + a.substr(0, a.find('=')) + "'";
        return "unexpected argument '" + a + "'";
    }
    return std::nullopt;
}

// CLI11 runs out of arguments only at the end: the last one is the option that lacks its value.
std::optional<std::string> missingValue(CLI::App& app, std::span<const std::string_view> args) {
    if (args.empty()) return std::nullopt;
    const std::string last(args.back().substr(0, args.back().find('=')));
    if (!last.starts_with("-") || app.get_option_no_throw(last) == nullptr) return std::nullopt;
    return last + " needs a value";
}

}  // namespace

CommandParser::CommandParser(std::string usage)
    : app_(std::make_unique<CLI::App>()), usage_(std::move(usage)) {
    // Help is ours (the hand-written usage), and only where the command has a usage to show.
    app_->set_help_flag(usage_.empty() ? "" : "-h,--help");
    app_->formatter_fn([this](const CLI::App*, std::string, CLI::AppFormatMode) { return usage_; });
    // Every occurrence reaches its Setter (trigger_on_parse); addOption refuses the second one of
    // an option that takes one value.
    app_->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

CommandParser::~CommandParser() = default;

void CommandParser::addOption(const std::string& names, Setter set, bool repeatable) {
    if (!repeatable) {
        set = [this, set = std::move(set)](std::string_view option, const std::string& value) -> std::optional<std::string> {
            if (++occurrences_[std::string(option)] > 1)
                return std::string(option) + " is given twice; it takes one value";
            return set(option, value);
        };
    }
    // Checked as soon as it is read: the first bad value in command-line order is the one reported.
    app_->add_option_function<std::string>(names, throwing(names, std::move(set)))
        ->trigger_on_parse();
}

void CommandParser::option(const std::string& names, Setter set) {
    addOption(names, std::move(set), false);
}

void CommandParser::repeatableOption(const std::string& names, Setter set) {
    addOption(names, std::move(set), true);
}

// The text options and arguments are file and folder names, and an empty one names nothing: it
// would otherwise read as "not given" (a path silently not played, a file not written) or as the
// current folder.
void CommandParser::option(const std::string& names, std::string& target) {
    option(names, nonEmptyText(target));
}

void CommandParser::flag(const std::string& names, std::function<void()> set) {
    app_->add_flag_callback(names, std::move(set));
}

void CommandParser::flag(const std::string& names, bool& target) {
    flag(names, [&target] { target = true; });
}

void CommandParser::flagPair(const std::string& on, const std::string& off, std::function<void(bool)> set) {
    // Shared by both callbacks: the first one given (0 none yet, 1 on, 2 off).
    auto first = std::make_shared<int>(0);
    flagPairStates_.push_back(first);
    const auto given = [on, off, first, set](bool value) {
        const int which = value ? 1 : 2;
        if (*first != 0 && *first != which)
            throw CLI::ValidationError(displayName(on) + " and " + displayName(off) + " are given together");
        *first = which;
        set(value);
    };
    app_->add_flag_callback(on, [given] { given(true); })->trigger_on_parse();
    app_->add_flag_callback(off, [given] { given(false); })->trigger_on_parse();
}

void CommandParser::otherModes(std::initializer_list<const char*> flags, std::initializer_list<const char*> options,
                               const std::string& where) {
    for (const char* name : flags)
        app_->add_flag_callback(name, [message = std::string(name) + " " + where] {
            throw CLI::ValidationError(message);
        })->trigger_on_parse();
    for (const char* name : options)
        option(name, [where](std::string_view option, const std::string&) -> std::optional<std::string> {
            return std::string(option) + " " + where;
        });
}

void CommandParser::positional(const std::string& name, Setter set) {
    app_->add_option_function<std::string>(name, throwing(name, std::move(set)));
}

void CommandParser::positional(const std::string& name, std::string& target) {
    positional(name, nonEmptyText(target));
}

void CommandParser::allowOthers() {
    app_->allow_extras();
}

namespace {

// Where CLI11 reads `--opt=VALUE` otherwise than `--opt VALUE`: it gives a flag the value (a
// `--quiet=no` that quietens), and takes `--opt=` with nothing after the `=` as no value at all,
// reading the next argument as the value instead (`--output= --quick` writes into a folder named
// --quick). A short option's `-o=FILE` it reads as the value "=FILE" (`-o=` wrote a file named
// "="). Here a flag with a value is an error (returned; the flag is passed without it, so that
// an unknown option elsewhere still takes precedence), `--opt=` passes the empty value, and
// `-o=VALUE` is `-o VALUE`, as the usage promises for every option.
std::optional<std::string> normalizeAssignments(const CLI::App& app, std::span<const std::string_view> args,
                                                std::vector<std::string>& out) {
    std::optional<std::string> flagWithValue;
    bool optionsEnded = false;
    for (const std::string_view a : args) {
        if (a == "--") optionsEnded = true;
        const bool longForm = a.starts_with("--");
        const size_t eq = longForm ? a.find('=') : (a.size() > 2 && a[0] == '-' && a[2] == '=' ? 2 : a.npos);
        if (optionsEnded || eq == std::string_view::npos) {
            out.emplace_back(a);
            continue;
        }
        const std::string name(a.substr(0, eq));
        const CLI::Option* option = app.get_option_no_throw(name);
        if (option != nullptr && option->get_expected_max() == 0) {
            // Named as the other messages name an option: by its long name where it has one.
            const auto& longNames = option->get_lnames();
            const std::string shown = longNames.empty() ? name : "--" + longNames.front();
            if (!flagWithValue) flagWithValue = shown + " takes no value";
            out.push_back(name);
        } else if (option != nullptr && (eq + 1 == a.size() || !longForm)) {
            out.push_back(name);
            out.emplace_back(a.substr(eq + 1));
        } else {
            out.emplace_back(a);
        }
    }
    return flagWithValue;
}

}  // namespace

ParseResult CommandParser::parse(std::span<const std::string_view> args) {
    occurrences_.clear();
    for (const auto& state : flagPairStates_) *state = 0;
    std::vector<std::string> normalized;
    const std::optional<std::string> flagWithValue = normalizeAssignments(*app_, args, normalized);
    try {
        app_->parse(std::vector<std::string>(normalized.rbegin(), normalized.rend()));  // CLI11 takes them reversed
        const CLI::Option* help = app_->get_help_ptr();
        if (help != nullptr && help->count() > 0) return {.help = true, .error = std::nullopt};
        return {.help = false, .error = flagWithValue};
    } catch (const CLI::ParseError& e) {
        // The order of precedence: help wherever it stands, then an unknown option (rather than
        // the value check or missing value it may have caused), then what CLI11 or a Setter said.
        const CLI::Option* help = app_->get_help_ptr();
        if (help != nullptr && help->count() > 0) return {.help = true, .error = std::nullopt};
        if (auto unexpected = unexpectedArgument(app_->remaining()))
            return {.help = false, .error = unexpected};
        if (flagWithValue) return {.help = false, .error = flagWithValue};
        if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) != nullptr)
            if (auto missing = missingValue(*app_, args)) return {.help = false, .error = missing};
        return {.help = false, .error = e.what()};
    }
}

namespace {

// The length of the well-formed UTF-8 sequence at the start of `s` (2 to 4 bytes, shortest form,
// no surrogates, at most U+10FFFF), or 0.
size_t utf8Sequence(std::string_view s) {
    const auto b = [&](size_t i) { return static_cast<unsigned char>(s[i]); };
    const unsigned char lead = b(0);
    const size_t n = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC0 ? 2 : 0;
    if (n == 0 || lead > 0xF4 || s.size() < n) return 0;
    for (size_t i = 1; i < n; ++i)
        if ((b(i) & 0xC0) != 0x80) return 0;
    if (n == 2 && lead < 0xC2) return 0;                       // overlong
    if (n == 3 && lead == 0xE0 && b(1) < 0xA0) return 0;       // overlong
    if (n == 3 && lead == 0xED && b(1) >= 0xA0) return 0;      // a surrogate
    if (n == 4 && lead == 0xF0 && b(1) < 0x90) return 0;       // overlong
    if (n == 4 && lead == 0xF4 && b(1) >= 0x90) return 0;      // beyond U+10FFFF
    return n;
}

// Characters that are well-formed UTF-8 but act on the terminal or the line: the C1 controls
// (U+0080-U+009F, among them CSI and NEL), the line and paragraph separators (U+2028, U+2029)
// and the bidirectional overrides and isolates (U+202A-U+202E, U+2066-U+2069), which can make a
// file name read as another.
bool isInvisibleControl(std::string_view seq) {
    const auto b = [&](size_t i) { return static_cast<unsigned char>(seq[i]); };
    if (seq.size() == 2) return b(0) == 0xC2 && b(1) < 0xA0;
    if (seq.size() != 3 || b(0) != 0xE2) return false;
    return (b(1) == 0x80 && b(2) >= 0xA8 && b(2) <= 0xAE) || (b(1) == 0x81 && b(2) >= 0xA6 && b(2) <= 0xA9);
}

}  // namespace

std::string oneLine(std::string_view message, size_t maxBytes) {
    std::string out;
    out.reserve(std::min(message.size(), maxBytes) + 40);
    const auto escape = [&out](unsigned char u) {
        static const char kHex[] = "0123456789abcdef";
        ((out += "\\x") += kHex[u >> 4]) += kHex[u & 15];
    };
    for (size_t i = 0; i < message.size(); ++i) {
        if (out.size() >= maxBytes) {
            const size_t left = message.size() - i;
            out += "... (" + std::to_string(left) + (left == 1 ? " more byte)" : " more bytes)");
            break;
        }
        const char c = message[i];
        const auto u = static_cast<unsigned char>(c);
        if (u >= 0x80) {
            const size_t n = utf8Sequence(message.substr(i));
            if (n == 0) {
                escape(u);
                continue;
            }
            if (isInvisibleControl(message.substr(i, n))) {
                for (size_t k = 0; k < n; ++k) escape(static_cast<unsigned char>(message[i + k]));
            } else {
                out.append(message.substr(i, n));
            }
            i += n - 1;
        } else if (u >= 0x20 && u != 0x7F) {
            out += c;
        } else if (c == '\n') {
            out += "\\n";
        } else if (c == '\r') {
            out += "\\r";
        } else if (c == '\t') {
            out += "\\t";
        } else {
            escape(u);
        }
    }
    return out;
}

int fail(std::string_view command, std::string_view message) {
    const std::string line = oneLine(message, kMaxMessageBytes + 100);  // room for usageError's hint
    std::fprintf(stderr, "%.*s: %s\n", static_cast<int>(command.size()), command.data(), line.c_str());
    return 2;
}

void warn(std::string_view command, std::span<const std::string> warnings) {
    for (const std::string& w : warnings)
        std::fprintf(stderr, "%.*s: warning: %s\n", static_cast<int>(command.size()), command.data(), oneLine(w).c_str());
}

int usageError(std::string_view command, std::string_view message) {
    // The hint after the message made one line, so that a long message does not cut it off.
    return fail(command, oneLine(message) + " (try " + std::string(command) + " --help)");
}

std::string commandName(std::string_view subcommand) {
    return subcommand.empty() ? std::string(kProgramName)
                              : std::string(kProgramName) + " " + std::string(subcommand);
}

std::optional<int> finishParse(const ParseResult& result, std::string_view command,
                               std::string_view usage) {
    if (result.help) {
        std::fwrite(usage.data(), 1, usage.size(), stdout);
        return 0;
    }
    if (result.error) return usageError(command, *result.error);
    return std::nullopt;
}

}  // namespace vfc::cli
