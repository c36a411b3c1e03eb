#include "scene/gltf/node_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

namespace vfc {
namespace {

using std::to_string;

// The decimal exponent of a number token's leading digit ("120" 2, "0.05" -2, "3e-7" -7),
// saturating far beyond a double's range. Only its sign is used: to tell an overflow from an
// underflow, both of which lie hundreds of decades out.
int64_t decimalExponent(std::span<const char> token) {
    size_t i = token[0] == '-' ? 1 : 0;
    int64_t position = 0;  // of the next mantissa digit: 10^position
    int64_t leading = std::numeric_limits<int64_t>::min();
    size_t digitsBeforePoint = 0;
    for (size_t j = i; j < token.size() && token[j] >= '0' && token[j] <= '9'; ++j) ++digitsBeforePoint;
    position = static_cast<int64_t>(digitsBeforePoint) - 1;
    for (; i < token.size() && token[i] != 'e' && token[i] != 'E'; ++i) {
        if (token[i] == '.') continue;
        if (token[i] != '0' && leading == std::numeric_limits<int64_t>::min()) leading = position;
        --position;
    }
    if (leading == std::numeric_limits<int64_t>::min()) return 0;  // zero
    int64_t exponent = 0;
    if (i < token.size()) {
        ++i;  // the 'e'
        const bool negative = token[i] == '-';
        if (token[i] == '+' || token[i] == '-') ++i;
        for (; i < token.size(); ++i) exponent = std::min<int64_t>(exponent * 10 + (token[i] - '0'), 1'000'000'000);
        if (negative) exponent = -exponent;
    }
    return leading + exponent;
}

// The value of a number token (its grammar checked), as the JSON parser behind tinygltf reads
// it: nothing when it overflows a double (that parser refuses it), zero when it underflows, and
// an integer zero as +0 (it reads "-0" as the integer 0).
std::optional<double> numberValue(std::span<const char> token, bool isInteger) {
    double v = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
    if (ec == std::errc::result_out_of_range) {
        if (decimalExponent(token) > 0) return std::nullopt;
        return token[0] == '-' ? -0.0 : 0.0;
    }
    if (ec != std::errc() || end != token.data() + token.size()) return std::nullopt;  // not reached: grammar checked
    return isInteger && v == 0.0 ? 0.0 : v;
}

// A number's text for a message, cut short: a file may hold a number of a million digits.
std::string excerpt(std::span<const char> token) {
    constexpr size_t kMax = 40;
    return token.size() <= kMax ? std::string(token.begin(), token.end())
                                : std::string(token.begin(), token.begin() + kMax) + "...";
}

// A JSON reader over the text, RFC 8259 strict. Each step returns false on an error and leaves
// the reason and its byte offset in error()/errorAt().
class JsonCursor {
public:
    explicit JsonCursor(std::span<const char> text) : t_(text) {}

    [[nodiscard]] size_t pos() const { return pos_; }
    void seek(size_t pos) { pos_ = pos; }
    [[nodiscard]] const char* error() const { return error_; }
    [[nodiscard]] size_t errorAt() const { return errorAt_; }

    void skipWhitespace() {
        while (pos_ < t_.size() && (t_[pos_] == ' ' || t_[pos_] == '\t' || t_[pos_] == '\n' || t_[pos_] == '\r')) ++pos_;
    }
    [[nodiscard]] bool atEndOrNul() {
        skipWhitespace();
        return pos_ >= t_.size() || t_[pos_] == '\0';
    }
    // A UTF-8 byte order mark, which the JSON parser behind tinygltf skips at the start.
    void skipByteOrderMark() {
        if (pos_ == 0 && t_.size() >= 3 && std::memcmp(t_.data(), "\xEF\xBB\xBF", 3) == 0) pos_ = 3;
    }
    // The next character after whitespace ('\0' at the end of the text).
    [[nodiscard]] char peek() {
        skipWhitespace();
        return pos_ < t_.size() ? t_[pos_] : '\0';
    }
    bool expect(char c, const char* what) {
        if (peek() != c || pos_ >= t_.size()) return fail(what);
        ++pos_;
        return true;
    }
    // A string; its contents, decoded, go to `decoded` when given (code points above 0x7f as '?':
    // only member names are decoded, to compare them with ASCII ones).
    bool string(std::string* decoded) {
        if (!expect('"', "expected a string")) return false;
        while (true) {
            if (pos_ >= t_.size()) return fail("unterminated string");
            const auto c = static_cast<unsigned char>(t_[pos_]);
            if (c == '"') {
                ++pos_;
                return true;
            }
            if (c < 0x20) return fail("control character in a string");
            if (c == '\\') {
                if (!escape(decoded)) return false;
            } else if (c < 0x80) {
                if (decoded) decoded->push_back(static_cast<char>(c));
                ++pos_;
            } else {
                if (!utf8Sequence()) return false;
                if (decoded) decoded->push_back('?');
            }
        }
    }
    // A number's text, checked against the JSON grammar; `integer` says it has no fraction or
    // exponent.
    bool number(std::span<const char>& token, bool& integer) {
        skipWhitespace();
        const size_t start = pos_;
        auto digit = [&] { return pos_ < t_.size() && t_[pos_] >= '0' && t_[pos_] <= '9'; };
        auto digits = [&] {
            if (!digit()) return false;
            while (digit()) ++pos_;
            return true;
        };
        if (pos_ < t_.size() && t_[pos_] == '-') ++pos_;
        if (pos_ < t_.size() && t_[pos_] == '0')
            ++pos_;
        else if (!digits())
            return fail("expected a number");
        integer = true;
        if (pos_ < t_.size() && t_[pos_] == '.') {
            ++pos_;
            integer = false;
            if (!digits()) return fail("expected digits after the decimal point");
        }
        if (pos_ < t_.size() && (t_[pos_] == 'e' || t_[pos_] == 'E')) {
            ++pos_;
            integer = false;
            if (pos_ < t_.size() && (t_[pos_] == '+' || t_[pos_] == '-')) ++pos_;
            if (!digits()) return fail("expected digits in the exponent");
        }
        token = t_.subspan(start, pos_ - start);
        return true;
    }
    // Any value, checked and skipped. Iterative, and as deep as the text nests (so does the JSON
    // parser behind tinygltf): a file's extras may nest deeper than a call stack.
    bool skipValue() {
        std::vector<char> open;  // '[' or '{' for each level entered
        while (true) {
            const char c = peek();
            if (c == '{' || c == '[') {
                ++pos_;
                open.push_back(c);
                if (peek() == (c == '{' ? '}' : ']')) {
                    ++pos_;
                    open.pop_back();
                } else if (c == '{') {
                    if (!memberName()) return false;
                    continue;  // the member's value is next
                } else {
                    continue;  // the first element is next
                }
            } else if (c == '"') {
                if (!string(nullptr)) return false;
            } else if (c == '-' || (c >= '0' && c <= '9')) {
                std::span<const char> token;
                bool integer = false;
                if (!number(token, integer)) return false;
                if (!numberValue(token, integer)) return fail("number overflow");
            } else if (!literal()) {
                return false;
            }
            // A value ended: close what it ends, then go on with the next element or member.
            while (true) {
                if (open.empty()) return true;
                const char close = open.back() == '{' ? '}' : ']';
                if (peek() == close) {
                    ++pos_;
                    open.pop_back();
                    continue;
                }
                if (!expect(',', open.back() == '{' ? "expected ',' or '}'" : "expected ',' or ']'")) return false;
                if (open.back() == '{' && !memberName()) return false;
                break;
            }
        }
    }
    // The elements of an array (the caller has seen its '['): `element()` reads each and returns
    // an error, the empty string for a syntax error left in the cursor, or nothing. `what` is the
    // syntax error between two elements.
    template <class Element>
    std::optional<std::string> elements(const char* what, Element&& element) {
        expect('[', "");
        if (peek() != ']') {
            while (true) {
                if (auto err = element()) return err;
                if (peek() == ']') break;
                if (!expect(',', what)) return std::string();
            }
        }
        expect(']', "");
        return std::nullopt;
    }
    // The members of an object (the caller has seen its '{'): `value(name)` reads each one's
    // value, with the same results as `element()` above.
    template <class Value>
    std::optional<std::string> members(const char* what, Value&& value) {
        expect('{', "");
        if (peek() != '}') {
            std::string name;
            while (true) {
                name.clear();
                if (!memberName(&name)) return std::string();
                if (auto err = value(name)) return err;
                if (peek() == '}') break;
                if (!expect(',', what)) return std::string();
            }
        }
        expect('}', "");
        return std::nullopt;
    }
    // A member's name and colon; the name decoded into `name` when given.
    bool memberName(std::string* name = nullptr) {
        if (peek() != '"') return fail("expected a member name");
        if (!string(name)) return false;
        return expect(':', "expected ':'");
    }
    bool fail(const char* what) {
        error_ = what;
        errorAt_ = pos_;
        return false;
    }

private:
    bool literal() {
        for (const char* word : {"true", "false", "null"}) {
            const size_t n = std::strlen(word);
            if (t_.size() - pos_ >= n && std::memcmp(t_.data() + pos_, word, n) == 0) {
                pos_ += n;
                return true;
            }
        }
        return fail("expected a value");
    }
    bool hex4(uint32_t& out) {
        out = 0;
        for (int i = 0; i < 4; ++i, ++pos_) {
            if (pos_ >= t_.size()) return fail("unterminated \\u escape");
            const char h = t_[pos_];
            const int v = h >= '0' && h <= '9' ? h - '0' : h >= 'a' && h <= 'f' ? h - 'a' + 10 : h >= 'A' && h <= 'F' ? h - 'A' + 10 : -1;
            if (v < 0) return fail("\\u must be followed by four hex digits");
            out = out * 16 + static_cast<uint32_t>(v);
        }
        return true;
    }
    bool escape(std::string* decoded) {
        ++pos_;  // the backslash
        if (pos_ >= t_.size()) return fail("unterminated string");
        const char e = t_[pos_++];
        static constexpr char kFrom[] = "\"\\/bfnrt", kTo[] = "\"\\/\b\f\n\r\t";
        if (const char* f = std::strchr(kFrom, e); f && e != '\0') {
            if (decoded) decoded->push_back(kTo[f - kFrom]);
            return true;
        }
        if (e != 'u') return fail("invalid escape in a string");
        uint32_t cp = 0;
        if (!hex4(cp)) return false;
        if (cp >= 0xDC00 && cp <= 0xDFFF) return fail("a low surrogate \\u escape without a high one");
        if (cp >= 0xD800 && cp <= 0xDBFF) {
            uint32_t low = 0;
            if (t_.size() - pos_ < 2 || t_[pos_] != '\\' || t_[pos_ + 1] != 'u')
                return fail("a high surrogate \\u escape must be followed by a low one");
            pos_ += 2;
            if (!hex4(low)) return false;
            if (low < 0xDC00 || low > 0xDFFF) return fail("a high surrogate \\u escape must be followed by a low one");
        }
        if (decoded) decoded->push_back(cp < 0x80 ? static_cast<char>(cp) : '?');
        return true;
    }
    // One multi-byte UTF-8 character (RFC 3629: no overlong forms, surrogates or values above U+10FFFF).
    bool utf8Sequence() {
        const auto b0 = static_cast<unsigned char>(t_[pos_]);
        size_t more = 0;
        unsigned char lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
        if (b0 >= 0xC2 && b0 <= 0xDF) more = 1;
        else if (b0 == 0xE0) more = 2, lo = 0xA0;
        else if ((b0 >= 0xE1 && b0 <= 0xEC) || b0 == 0xEE || b0 == 0xEF) more = 2;
        else if (b0 == 0xED) more = 2, hi = 0x9F;
        else if (b0 == 0xF0) more = 3, lo = 0x90;
        else if (b0 >= 0xF1 && b0 <= 0xF3) more = 3;
        else if (b0 == 0xF4) more = 3, hi = 0x8F;
        else return fail("ill-formed UTF-8 in a string");
        if (t_.size() - pos_ <= more) return fail("ill-formed UTF-8 in a string");
        for (size_t i = 1; i <= more; ++i) {
            const auto b = static_cast<unsigned char>(t_[pos_ + i]);
            if (b < (i == 1 ? lo : 0x80) || b > (i == 1 ? hi : 0xBF)) return fail("ill-formed UTF-8 in a string");
        }
        pos_ += more + 1;
        return true;
    }

    std::span<const char> t_;
    size_t pos_ = 0;
    const char* error_ = "";
    size_t errorAt_ = 0;
};

// Reads the nodes array at the cursor into a table. Errors name the node.
class NodeArrayReader {
public:
    NodeArrayReader(JsonCursor& in, GltfNodes& out) : in_(in), out_(out) {}

    // A syntax error is left in the cursor (and the result is the empty string); a well-formed
    // array with a bad node gives that node's message.
    std::optional<std::string> read() {
        if (in_.peek() != '[') return std::string("\"nodes\" is not an array");
        return in_.elements("expected ',' or ']' after a node", [&]() -> std::optional<std::string> {
            if (out_.nodes.size() >= std::numeric_limits<int32_t>::max()) return std::string("too many nodes");
            return node();
        });
    }

private:
    std::string name() const { return "node " + to_string(out_.nodes.size()); }

    std::optional<std::string> node() {
        if (in_.peek() != '{') return name() + " is not an object";
        GltfNode n;
        n.firstChild = static_cast<uint32_t>(out_.children.size());
        Transform t;
        uint32_t seen = 0;  // a bit per member read below, to refuse a repeated one
        auto value = [&](const std::string& key) -> std::optional<std::string> {
            static constexpr const char* kRead[] = {"mesh", "camera", "children", "matrix", "translation", "rotation", "scale"};
            const auto* found = std::find_if(std::begin(kRead), std::end(kRead), [&](const char* k) { return key == k; });
            const auto bit = found == std::end(kRead) ? 0u : 1u << (found - std::begin(kRead));
            if (bit && (seen & bit)) return name() + " has \"" + key + "\" twice";
            seen |= bit;
            if (key == "mesh") return integer(key, n.mesh);
            if (key == "camera") return integer(key, n.camera);
            if (key == "children") return children();
            if (key == "matrix") return numbers(key, t.matrix, 16, kHasMatrix, t);
            if (key == "translation") return numbers(key, t.translation, 3, kHasTranslation, t);
            if (key == "rotation") return numbers(key, t.rotation, 4, kHasRotation, t);
            if (key == "scale") return numbers(key, t.scale, 3, kHasScale, t);
            if (!in_.skipValue()) return std::string();
            return std::nullopt;
        };
        if (auto err = in_.members("expected ',' or '}' in a node", value)) return err;
        n.childCount = static_cast<uint32_t>(out_.children.size() - n.firstChild);
        n.firstValue = static_cast<uint32_t>(out_.values.size());
        n.transform = t.has;
        if (out_.values.size() > std::numeric_limits<uint32_t>::max() - 26) return std::string("too many nodes");
        auto append = [&](uint8_t bit, const double* v, size_t count) {
            if (t.has & bit) out_.values.insert(out_.values.end(), v, v + count);
        };
        append(kHasMatrix, t.matrix, 16);
        append(kHasTranslation, t.translation, 3);
        append(kHasRotation, t.rotation, 4);
        append(kHasScale, t.scale, 3);
        out_.nodes.push_back(n);
        return std::nullopt;
    }

    struct Transform {
        double matrix[16], translation[3], rotation[4], scale[3];
        uint8_t has = 0;
    };

    // The text of the number that comes next, or "node N: KEY is not EXPECTED" when a value of
    // another type does.
    std::optional<std::string> numberText(const std::string& key, const char* expected, std::span<const char>& token,
                                          bool& isInteger) {
        const char c = in_.peek();
        if (!(c == '-' || (c >= '0' && c <= '9'))) return name() + ": " + key + " is not " + expected;
        if (!in_.number(token, isInteger)) return std::string();
        return std::nullopt;
    }

    // An index: an integer in 32 bits (-1 is kept: tinygltf reads it as "none").
    std::optional<std::string> integer(const std::string& what, int32_t& out) {
        std::span<const char> token;
        bool isInteger = false;
        if (auto err = numberText(what, "an integer", token, isInteger)) return err;
        int64_t v = 0;
        const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
        if (!isInteger || ec != std::errc() || end != token.data() + token.size())
            return name() + ": " + what + " is not an integer (" + excerpt(token) + ")";
        if (v < std::numeric_limits<int32_t>::min() || v > std::numeric_limits<int32_t>::max())
            return name() + ": " + what + " " + excerpt(token) + " is out of range";
        out = static_cast<int32_t>(v);
        return std::nullopt;
    }

    std::optional<std::string> children() {
        if (in_.peek() != '[') return name() + ": children is not an array";
        return in_.elements("expected ',' or ']' in children", [&]() -> std::optional<std::string> {
            int32_t c = 0;
            if (auto err = integer("child", c)) return err;
            if (out_.children.size() >= std::numeric_limits<uint32_t>::max()) return std::string("too many children");
            out_.children.push_back(c);
            return std::nullopt;
        });
    }

    // An array of exactly `count` numbers.
    std::optional<std::string> numbers(const std::string& key, double* out, size_t count, uint8_t bit, Transform& t) {
        if (in_.peek() != '[') return name() + ": " + key + " is not an array of numbers";
        size_t n = 0;
        auto element = [&]() -> std::optional<std::string> {
            double v = 0;
            if (auto err = number(key, v)) return err;
            if (n < count) out[n] = v;
            ++n;
            return std::nullopt;
        };
        if (auto err = in_.elements("expected ',' or ']' in a number array", element)) return err;
        if (n != count)
            return name() + ": " + key + " has " + to_string(n) + " values, expected " + to_string(count);
        t.has |= bit;
        return std::nullopt;
    }

    std::optional<std::string> number(const std::string& key, double& out) {
        std::span<const char> token;
        bool isInteger = false;
        if (auto err = numberText(key, "an array of numbers", token, isInteger)) return err;
        const std::optional<double> value = numberValue(token, isInteger);
        if (!value) return name() + ": " + key + ": number overflow (" + excerpt(token) + ")";
        out = *value;
        return std::nullopt;
    }

    JsonCursor& in_;
    GltfNodes& out_;
};

std::string lineAndColumn(std::span<const char> text, size_t at) {
    const auto before = text.first(std::min(at, text.size()));
    const auto line = 1 + std::count(before.begin(), before.end(), '\n');
    const auto lastBreak = std::find(before.rbegin(), before.rend(), '\n');
    const auto column = 1 + (lastBreak - before.rbegin());
    return "line " + to_string(line) + ", column " + to_string(column);
}

}  // namespace

NodeReadResult readNodes(std::span<char> json, GltfNodes& out) {
    out = GltfNodes{};
    NodeReadResult result;
    JsonCursor in(json);
    size_t begin = 0, end = 0;
    bool found = false;
    std::optional<std::string> nodeError;
    auto unscanned = [&] {
        out = GltfNodes{};
        return NodeReadResult{};
    };
    // A syntax error outside the nodes array leaves the text to tinygltf (the empty string); the
    // nodes' own errors are complete messages.
    auto value = [&](const std::string& key) -> std::optional<std::string> {
        if (key != "nodes") return in.skipValue() ? std::nullopt : std::optional<std::string>("");
        if (found) return std::string("invalid glTF: the top-level object has \"nodes\" twice");
        found = true;
        in.skipWhitespace();
        begin = in.pos();
        if (auto err = NodeArrayReader(in, out).read()) {
            if (err->empty())  // a syntax error: the text stays as it is, tinygltf's parse meets it too
                return "invalid glTF: nodes: " + std::string(in.error()) + " at " + lineAndColumn(json, in.errorAt());
            // A node refused for its content: the array is well-formed JSON all the same (skipped
            // to its end here), so it is blanked and tinygltf parses only the rest before the
            // importer reports this; without that, a refused file of millions of nodes would cost
            // what this reader saves.
            nodeError = "invalid glTF: " + *err;
            out = GltfNodes{};
            in.seek(begin);
            if (!in.skipValue()) return nodeError;  // it is not: the node's own reason says more
        }
        end = in.pos();
        return std::nullopt;
    };
    in.skipByteOrderMark();
    if (in.peek() != '{') return unscanned();
    if (auto err = in.members("", value)) {
        if (err->empty()) return unscanned();
        out = GltfNodes{};
        result.scanned = true;
        result.error = *err;
        return result;
    }
    // The JSON parser behind tinygltf stops at a NUL byte (a GLB chunk padded with zeros).
    if (!in.atEndOrNul()) return unscanned();
    if (found) {
        // "[]" in place of the array, spaces after it; line breaks stay, so that tinygltf's
        // messages about the rest of the text give the same lines.
        json[begin] = '[';
        json[begin + 1] = ']';
        for (size_t i = begin + 2; i < end; ++i)
            if (json[i] != '\n') json[i] = ' ';
    }
    result.scanned = true;
    result.error = nodeError;
    return result;
}

}  // namespace vfc
