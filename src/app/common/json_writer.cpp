#include "app/common/json_writer.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace vfc {

void JsonWriter::separate() {
    if (afterKey_) {
        afterKey_ = false;
        return;
    }
    if (!first_.empty()) {
        if (!first_.back()) out_ += ',';
        first_.back() = false;
    }
    flushNewline();
}

void JsonWriter::flushNewline() {
    if (newline_) out_ += '\n';
    newline_ = false;
}

JsonWriter& JsonWriter::beginObject() {
    separate();
    out_ += '{';
    first_.push_back(true);
    return *this;
}
JsonWriter& JsonWriter::endObject() {
    flushNewline();
    out_ += '}';
    first_.pop_back();
    return *this;
}
JsonWriter& JsonWriter::beginArray() {
    separate();
    out_ += '[';
    first_.push_back(true);
    return *this;
}
JsonWriter& JsonWriter::endArray() {
    flushNewline();
    out_ += ']';
    first_.pop_back();
    return *this;
}
JsonWriter& JsonWriter::key(std::string_view k) {
    value(k);
    out_ += ':';
    afterKey_ = true;
    return *this;
}

JsonWriter& JsonWriter::value(std::string_view s) {
    separate();
    out_ += '"';
    for (const char c : s) {
        switch (c) {
            case '"': out_ += "\\\""; break;
            case '\\': out_ += "\\\\"; break;
            case '\n': out_ += "\\n"; break;
            case '\t': out_ += "\\t"; break;
            case '\r': out_ += "\\r"; break;
            default:
                if (static_cast<unsigned char>(c) < 0x20) {
                    char buf[8];
                    std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
                    out_ += buf;
                } else {
                    out_ += c;
                }
        }
    }
    out_ += '"';
    return *this;
}

template <typename T>
static void appendNumber(std::string& out, T v) {
    char buf[40];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

JsonWriter& JsonWriter::value(float f) {
    separate();
    if (!std::isfinite(f))
        out_ += "null";
    else
        appendNumber(out_, f);
    return *this;
}
JsonWriter& JsonWriter::value(double d) {
    separate();
    if (!std::isfinite(d))
        out_ += "null";
    else
        appendNumber(out_, d);
    return *this;
}
JsonWriter& JsonWriter::value(int64_t i) {
    separate();
    appendNumber(out_, i);
    return *this;
}
JsonWriter& JsonWriter::value(uint64_t u) {
    separate();
    appendNumber(out_, u);
    return *this;
}
JsonWriter& JsonWriter::value(bool b) {
    separate();
    out_ += b ? "true" : "false";
    return *this;
}
JsonWriter& JsonWriter::floats(const float* v, int n) {
    beginArray();
    for (int i = 0; i < n; ++i) value(v[i]);
    return endArray();
}
JsonWriter& JsonWriter::newline() {
    newline_ = true;
    return *this;
}

}  // namespace vfc
