// The rules every vfcview command follows because they all parse with cli::CommandParser.
#include "app/cli/command_parser.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "app/cli/option_values.h"

namespace vfc::cli {
namespace {

// A small command: SCENE, --frames N (>= 1), -n/--name TEXT, --tag (repeatable, collected), -q/--quiet.
struct Parsed {
    std::string scene, name;
    int frames = 0;
    std::vector<std::string> tags;
    bool quiet = false;
    ParseResult result;
};

Parsed parse(std::vector<std::string_view> args) {
    Parsed p;
    CommandParser parser("usage text\n");
    parser.positional("SCENE", p.scene);
    parser.option("--frames", wholeNumber(p.frames, 1));
    parser.option("-n,--name", p.name);
    parser.repeatableOption("--tag",
                            [&p](std::string_view, const std::string& v) -> std::optional<std::string> {
                                p.tags.push_back(v);
                                return std::nullopt;
                            });
    parser.flag("-q,--quiet", p.quiet);
    p.result = parser.parse(args);
    return p;
}

std::string errorOf(std::vector<std::string_view> args) {
    return parse(std::move(args)).result.error.value_or("(none)");
}

// What the commands print is one line whatever a message quotes (a fuzzed --culler held a newline).
TEST(OneLine, WritesControlCharactersAsEscapes) {
    EXPECT_EQ(oneLine("plain 'text' ok"), "plain 'text' ok");
    EXPECT_EQ(oneLine("unknown culler 'a\nb'"), "unknown culler 'a\\nb'");
    EXPECT_EQ(oneLine(std::string("x\0y\r\t\x7f\x1b", 7)), "x\\x00y\\r\\t\\x7f\\x1b");
    EXPECT_EQ(oneLine("caf\xc3\xa9"), "caf\xc3\xa9") << "UTF-8 stays as it is";
    EXPECT_EQ(oneLine("\xf0\x9f\x99\x82 \xe2\x82\xac"), "\xf0\x9f\x99\x82 \xe2\x82\xac");
}

// A binary file's header or a 2 MB line quoted in an error stays a readable line.
TEST(OneLine, EscapesWhatIsNotUtf8AndCutsLongMessages) {
    EXPECT_EQ(oneLine("\x7f" "ELF\x02\x01"), "\\x7fELF\\x02\\x01");
    EXPECT_EQ(oneLine("a\xff\xc3"), "a\\xff\\xc3") << "a lone byte and a truncated sequence";
    EXPECT_EQ(oneLine("\xc0\xaf \xed\xa0\x80"), "\\xc0\\xaf \\xed\\xa0\\x80") << "overlong, surrogate";
    const std::string huge(5000, 'x');
    const std::string cut = oneLine("got '" + huge + "'");
    EXPECT_EQ(cut.size(), kMaxMessageBytes + std::string("... (4006 more bytes)").size());
    EXPECT_TRUE(cut.ends_with("... (4006 more bytes)")) << cut.substr(cut.size() - 40);
    EXPECT_EQ(oneLine(std::string(kMaxMessageBytes, 'y')), std::string(kMaxMessageBytes, 'y')) << "not cut at the limit";
    EXPECT_EQ(oneLine(std::string(kMaxMessageBytes + 1, 'y')), std::string(kMaxMessageBytes, 'y') + "... (1 more byte)");
    // Well-formed UTF-8 that a terminal acts on: CSI (U+009B), a line separator, a right-to-left
    // override. Each byte escaped; a letter beside them kept.
    EXPECT_EQ(oneLine("a\xc2\x9b" "31m \xe2\x80\xa8 \xe2\x80\xae" "fdp.exe \xc2\xa0"),
              "a\\xc2\\x9b31m \\xe2\\x80\\xa8 \\xe2\\x80\\xaefdp.exe \xc2\xa0");
}

TEST(CommandParser, TakesValuesAfterASpaceOrAnEqualsSign) {
    const Parsed a = parse({"hall", "--frames", "5", "--name", "x"});
    const Parsed b = parse({"hall", "--frames=5", "--name=x"});
    for (const Parsed* p : {&a, &b}) {
        EXPECT_FALSE(p->result.error) << *p->result.error;
        EXPECT_EQ(p->scene, "hall");
        EXPECT_EQ(p->frames, 5);
        EXPECT_EQ(p->name, "x");
    }
    EXPECT_EQ(parse({"-n", "short"}).name, "short");
    EXPECT_EQ(parse({"--name=a=b"}).name, "a=b") << "only the first '=' separates";
}

TEST(CommandParser, OptionsAndPositionalsInAnyOrder) {
    const Parsed p = parse({"--quiet", "--frames", "2", "hall"});
    EXPECT_FALSE(p.result.error);
    EXPECT_EQ(p.scene, "hall");
    EXPECT_TRUE(p.quiet);
}

TEST(CommandParser, DoubleDashEndsTheOptions) {
    const Parsed p = parse({"--quiet", "--", "-x.glb"});
    EXPECT_FALSE(p.result.error) << *p.result.error;
    EXPECT_EQ(p.scene, "-x.glb");
    EXPECT_EQ(parse({"--", "--help"}).scene, "--help");
    EXPECT_FALSE(parse({"--", "--help"}).result.help);
    EXPECT_EQ(errorOf({"-x.glb"}), "unknown option '-x.glb'") << "without --, it is an option";
}

TEST(CommandParser, UnknownOptionIsReportedAsUnknownWhereverItStands) {
    EXPECT_EQ(errorOf({"--bogus", "hall"}), "unknown option '--bogus'");
    EXPECT_EQ(errorOf({"hall", "--bogus"}), "unknown option '--bogus'")
        << "last: not 'needs a value'";
    EXPECT_EQ(errorOf({"hall", "--bogus=3"}), "unknown option '--bogus'");
    EXPECT_EQ(errorOf({"--bogus", "--frames"}), "unknown option '--bogus'")
        << "before the missing value it caused";
    EXPECT_EQ(errorOf({"-z"}), "unknown option '-z'");
}

TEST(CommandParser, MissingValueNeedsAValue) {
    EXPECT_EQ(errorOf({"hall", "--frames"}), "--frames needs a value");
    EXPECT_EQ(errorOf({"hall", "-n"}), "-n needs a value");
}

// Text values are file names: an empty one names nothing. `--opt=` is the empty value, never a
// way to take the next argument as the value.
TEST(CommandParser, AnEmptyTextIsNoValue) {
    EXPECT_EQ(errorOf({"hall", "--name="}), "--name needs a value, not an empty one");
    EXPECT_EQ(errorOf({"hall", "--name", ""}), "--name needs a value, not an empty one");
    EXPECT_EQ(errorOf({"hall", "--name=", "--quiet"}), "--name needs a value, not an empty one");
    EXPECT_FALSE(parse({"hall", "--name=", "--quiet"}).quiet) << "--quiet was no value of --name";
    EXPECT_EQ(errorOf({"hall", "--frames="}), "--frames must be a whole number >= 1, not ''");
    EXPECT_EQ(errorOf({""}), "SCENE needs a value, not an empty one");
    EXPECT_EQ(errorOf({"--", ""}), "SCENE needs a value, not an empty one");
}

// `-n=VALUE` is `-n VALUE`, as `--name=VALUE` is `--name VALUE` (CLI11 alone read "=VALUE": `-o=`
// wrote a file named "=").
TEST(CommandParser, AShortOptionTakesItsValueAfterAnEqualsSign) {
    EXPECT_EQ(parse({"hall", "-n=lobby"}).name, "lobby");
    EXPECT_EQ(parse({"hall", "-nlobby"}).name, "lobby") << "attached, as POSIX reads it";
    EXPECT_EQ(parse({"hall", "-n", "=lobby"}).name, "=lobby") << "a separate value is taken as it is";
    EXPECT_EQ(errorOf({"hall", "-n="}), "--name needs a value, not an empty one");
    EXPECT_EQ(errorOf({"hall", "-z=1"}), "unknown option '-z'");
    EXPECT_EQ(errorOf({"hall", "-q=1"}), "--quiet takes no value") << "named by its long name";
    EXPECT_EQ(parse({"--", "-n=x"}).scene, "-n=x") << "after --, a positional";
}

TEST(CommandParser, AFlagTakesNoValue) {
    EXPECT_EQ(errorOf({"hall", "--quiet=no"}), "--quiet takes no value");
    EXPECT_EQ(errorOf({"hall", "--quiet="}), "--quiet takes no value");
    EXPECT_EQ(errorOf({"--quiet=1", "--bogus"}), "unknown option '--bogus'") << "an unknown option first";
    EXPECT_TRUE(parse({"--quiet=1", "--help"}).result.help) << "help first";
    EXPECT_FALSE(parse({"--", "--quiet=no"}).result.error) << "after --, a positional";
}

TEST(CommandParser, BadValueNamesTheOptionWhatItNeedsAndWhatItGot) {
    EXPECT_EQ(errorOf({"--frames", "0"}), "--frames must be a whole number >= 1, not '0'");
    EXPECT_EQ(errorOf({"--frames=ten"}), "--frames must be a whole number >= 1, not 'ten'");
    EXPECT_EQ(errorOf({"--frames", "ten", "--frames", "-1"}),
              "--frames must be a whole number >= 1, not 'ten'")
        << "the first bad value in command-line order";
}

TEST(CommandParser, ASurplusPositionalIsUnexpected) {
    EXPECT_EQ(errorOf({"a", "b"}), "unexpected argument 'b'");
    EXPECT_EQ(errorOf({"a", "--", "b"}), "unexpected argument 'b'");
}

TEST(CommandParser, ValuesMayLookLikeNumbersOrOptions) {
    EXPECT_EQ(parse({"--name", "-1"}).name, "-1");
    EXPECT_EQ(parse({"--name", "--quiet"}).name, "--quiet") << "a value is taken as it stands";
    EXPECT_EQ(parse({"-5"}).scene, "-5");
}

TEST(CommandParser, AnOptionOfOneValueIsGivenOnce) {
    const Parsed p = parse({"--tag", "a", "--tag=b", "--quiet", "--quiet", "--frames", "3"});
    EXPECT_FALSE(p.result.error) << *p.result.error;
    EXPECT_EQ(p.tags, (std::vector<std::string>{"a", "b"})) << "a repeatable option sees each value in order";
    EXPECT_EQ(p.frames, 3);
    EXPECT_TRUE(p.quiet) << "a flag given twice is the flag";
    EXPECT_EQ(errorOf({"--frames", "2", "--frames", "3"}), "--frames is given twice; it takes one value");
    EXPECT_EQ(errorOf({"-n", "a", "--name=b"}), "--name is given twice; it takes one value")
        << "the short and the long name are one option";
    EXPECT_EQ(errorOf({"--frames", "0", "--frames", "3"}), "--frames must be a whole number >= 1, not '0'")
        << "the first problem in command-line order";
}

TEST(CommandParser, AFlagAndItsOppositeAreNotGivenTogether) {
    for (const bool onFirst : {true, false}) {
        std::optional<bool> seen;
        CommandParser parser;
        parser.flagPair("--seed", "--no-seed", [&](bool on) { seen = on; });
        const std::vector<std::string_view> one{onFirst ? "--seed" : "--no-seed"};
        EXPECT_FALSE(parser.parse(one).error);
        EXPECT_EQ(seen, onFirst);
        const std::vector<std::string_view> same{"--no-seed", "--no-seed"};
        EXPECT_FALSE(parser.parse(same).error) << "a parse starts afresh; the same flag twice is that flag";
        const std::vector<std::string_view> both{onFirst ? "--seed" : "--no-seed", onFirst ? "--no-seed" : "--seed"};
        EXPECT_EQ(parser.parse(both).error.value_or(""), "--seed and --no-seed are given together");
    }
}

TEST(CommandParser, AnotherModesOptionIsNamedAsTheirs) {
    CommandParser parser;
    parser.otherModes({"--hud"}, {"--output"}, "is the capture's");
    const std::vector<std::string_view> option{"--output", "x.png"}, flag{"--hud"}, bare{"--output"};
    EXPECT_EQ(parser.parse(option).error.value_or(""), "--output is the capture's");
    EXPECT_EQ(parser.parse(flag).error.value_or(""), "--hud is the capture's");
    EXPECT_EQ(parser.parse(bare).error.value_or(""), "--output needs a value");
}

TEST(CommandParser, HelpWinsWhereverItStands) {
    EXPECT_TRUE(parse({"--help"}).result.help);
    EXPECT_TRUE(parse({"hall", "-h"}).result.help);
    EXPECT_TRUE(parse({"--help", "--frames", "0"}).result.help);
    EXPECT_TRUE(parse({"--bogus", "--help"}).result.help);
}

TEST(CommandParser, WithoutAUsageHelpIsAnUnknownOption) {
    CommandParser parser;
    const std::vector<std::string_view> args{"--help"};
    EXPECT_EQ(parser.parse(args).error.value_or(""), "unknown option '--help'");
}

TEST(CommandParser, AllowOthersReadsOnlyItsOwnFlags) {
    bool headless = false;
    CommandParser parser;
    parser.allowOthers();
    parser.flag("--headless", headless);
    const std::vector<std::string_view> args{"hall", "--frames", "3", "--headless", "--bogus"};
    EXPECT_FALSE(parser.parse(args).error);
    EXPECT_TRUE(headless);
    bool after = false;
    CommandParser p2;
    p2.allowOthers();
    p2.flag("--headless", after);
    const std::vector<std::string_view> args2{"--", "--headless"};
    EXPECT_FALSE(p2.parse(args2).error);
    EXPECT_FALSE(after) << "after --, it is a positional for the mode's parser";
}

TEST(CommandName, PrefixesEveryMessage) {
    EXPECT_EQ(commandName(), "vfcview");
    EXPECT_EQ(commandName("bench"), "vfcview bench");
}

TEST(OptionValues, SharedKinds) {
    int w = 0, h = 0;
    EXPECT_FALSE(resolution(w, h)("--resolution", "640x360"));
    EXPECT_EQ(w, 640);
    EXPECT_EQ(resolution(w, h)("--resolution", "0x1").value_or(""),
              "--resolution must be WxH, each 1..16384 (e.g. 1280x720), not '0x1'");
    HierarchyKind k = HierarchyKind::Authored;
    EXPECT_FALSE(hierarchyKind(k)("--hierarchy", "rebuilt"));
    EXPECT_EQ(k, HierarchyKind::Rebuilt);
    EXPECT_EQ(hierarchyKind(k)("--hierarchy", "flat").value_or(""),
              "--hierarchy must be authored or rebuilt, not 'flat'");
    uint64_t seed = 0;
    EXPECT_EQ(wholeNumber<uint64_t>(seed)("--seed", "-1").value_or(""),
              "--seed must be a whole number >= 0, not '-1'");
    int tolerance = 0;
    EXPECT_EQ(wholeNumber(tolerance, 0, 255)("--t", "256").value_or(""),
              "--t must be a whole number from 0 to 255, not '256'");
    double x = 0;
    EXPECT_TRUE(realNumber(x, "a fraction", [](double v) { return v <= 1; })("--x", "nan"));
    EXPECT_FALSE(realNumber(x, "a fraction", [](double v) { return v <= 1; })("--x", "0.25"));
    EXPECT_EQ(x, 0.25);
    std::string spec;
    EXPECT_FALSE(cullerSpec(spec)("--culler", "vfc-aabb:pc,np"));
    EXPECT_EQ(spec, "vfc-aabb:pc,np");
    EXPECT_TRUE(cullerSpec(spec)("--culler", "nope"));
    EXPECT_EQ(splitList("a,b,,c"), (std::vector<std::string>{"a", "b", "", "c"}));
    EXPECT_TRUE(splitList("").empty());
    EXPECT_EQ(splitList("a,"), (std::vector<std::string>{"a", ""})) << "a trailing comma leaves an empty item";
    EXPECT_EQ(splitList(","), (std::vector<std::string>{"", ""}));
}

}  // namespace
}  // namespace vfc::cli
