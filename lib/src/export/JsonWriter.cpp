#include <rbpf/export/JsonWriter.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace rbpf::exporter {

std::string jsonQuote(const std::string& s) {
    std::string out;
    out.reserve(s.size() + 2);
    out += '"';
    for (const char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        switch (c) {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\b':
                out += "\\b";
                break;
            case '\f':
                out += "\\f";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\r':
                out += "\\r";
                break;
            case '\t':
                out += "\\t";
                break;
            default:
                if (c < 0x20) {
                    char buf[8];
                    std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
                    out += buf;
                } else {
                    out += ch;
                }
        }
    }
    out += '"';
    return out;
}

JsonWriter::JsonWriter(int indent) : indent_(indent < 0 ? 0 : indent) {}

void JsonWriter::newline() {
    if (indent_ == 0) return;
    out_ += '\n';
    out_.append(stack_.size() * static_cast<std::size_t>(indent_), ' ');
}

// Commas and line breaks go in front of each value, so the writer never needs to look back.
void JsonWriter::beforeValue() {
    if (stack_.empty()) {
        if (wrote_root_) throw std::logic_error("JsonWriter: a second root value");
        wrote_root_ = true;
        return;
    }
    if (stack_.back() == Scope::Object) {
        if (!key_pending_) throw std::logic_error("JsonWriter: value in an object without a key");
        key_pending_ = false;
        return;
    }
    if (has_items_.back()) out_ += ',';
    has_items_.back() = true;
    newline();
}

void JsonWriter::raw(const std::string& text) {
    beforeValue();
    out_ += text;
}

JsonWriter& JsonWriter::key(const std::string& name) {
    if (stack_.empty() || stack_.back() != Scope::Object || key_pending_)
        throw std::logic_error("JsonWriter: key '" + name + "' outside an object");
    if (has_items_.back()) out_ += ',';
    has_items_.back() = true;
    newline();
    out_ += jsonQuote(name);
    out_ += indent_ ? ": " : ":";
    key_pending_ = true;
    return *this;
}

JsonWriter& JsonWriter::beginObject() {
    beforeValue();
    out_ += '{';
    stack_.push_back(Scope::Object);
    has_items_.push_back(false);
    return *this;
}

JsonWriter& JsonWriter::beginArray() {
    beforeValue();
    out_ += '[';
    stack_.push_back(Scope::Array);
    has_items_.push_back(false);
    return *this;
}

JsonWriter& JsonWriter::endObject() {
    if (stack_.empty() || stack_.back() != Scope::Object || key_pending_)
        throw std::logic_error("JsonWriter: unbalanced endObject");
    const bool had = has_items_.back();
    stack_.pop_back();
    has_items_.pop_back();
    if (had) newline();
    out_ += '}';
    return *this;
}

JsonWriter& JsonWriter::endArray() {
    if (stack_.empty() || stack_.back() != Scope::Array)
        throw std::logic_error("JsonWriter: unbalanced endArray");
    const bool had = has_items_.back();
    stack_.pop_back();
    has_items_.pop_back();
    if (had) newline();
    out_ += ']';
    return *this;
}

JsonWriter& JsonWriter::value(double v) {
    if (!std::isfinite(v)) {
        raw("null");
        return *this;
    }
    // The shortest of 15 or 17 significant digits that reads back as the same double.
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.15g", v);
    if (std::strtod(buf, nullptr) != v) std::snprintf(buf, sizeof buf, "%.17g", v);
    raw(buf);
    return *this;
}

JsonWriter& JsonWriter::value(std::int64_t v) {
    raw(std::to_string(v));
    return *this;
}

JsonWriter& JsonWriter::value(std::uint64_t v) {
    raw(std::to_string(v));
    return *this;
}

JsonWriter& JsonWriter::value(bool v) {
    raw(v ? "true" : "false");
    return *this;
}

JsonWriter& JsonWriter::value(const std::string& v) {
    raw(jsonQuote(v));
    return *this;
}

JsonWriter& JsonWriter::null() {
    raw("null");
    return *this;
}

}  // namespace rbpf::exporter
