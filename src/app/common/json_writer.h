#pragma once
// A minimal streaming JSON writer: the exports hold a million nodes, far too many for a DOM.
// Numbers use the shortest text that reads back to the same float (std::to_chars), so an export
// round-trips bit for bit; non-finite numbers, which JSON cannot hold, are written as null.
// The caller is responsible for well-formed nesting; keys and strings are escaped.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace vfc {

class JsonWriter {
public:
    JsonWriter& beginObject();
    JsonWriter& endObject();
    JsonWriter& beginArray();
    JsonWriter& endArray();
    JsonWriter& key(std::string_view k);
    JsonWriter& value(std::string_view s);
    JsonWriter& value(const char* s) { return value(std::string_view(s)); }
    JsonWriter& value(float f);
    JsonWriter& value(double d);
    JsonWriter& value(int64_t i);
    JsonWriter& value(uint64_t u);
    JsonWriter& value(int32_t i) { return value(static_cast<int64_t>(i)); }
    JsonWriter& value(uint32_t u) { return value(static_cast<uint64_t>(u)); }
    JsonWriter& value(bool b);
    JsonWriter& floats(const float* v, int n);  // an array of n floats
    // Cosmetic: the next element starts a new line (after its comma), e.g. one node per line.
    JsonWriter& newline();

    [[nodiscard]] const std::string& text() const { return out_; }
    [[nodiscard]] std::string take() { return std::move(out_); }

private:
    void separate();  // a comma before the next element unless it opens a container
    void flushNewline();
    std::string out_;
    bool newline_ = false;
    std::vector<bool> first_;  // per open container: no element written yet
    bool afterKey_ = false;
};

}  // namespace vfc
