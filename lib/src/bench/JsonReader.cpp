#include "JsonReader.h"

#include <rbpf/core/Errors.h>
#include <rbpf/core/NumberText.h>

#include <cstring>
#include <limits>

namespace rbpf::bench {

namespace {

class Parser {
   public:
    Parser(const std::string& text, const std::string& source) : s_(text), source_(source) {}

    JsonValue document() {
        JsonValue v = value();
        skipSpace();
        if (pos_ != s_.size()) fail("trailing characters");
        return v;
    }

   private:
    [[noreturn]] void fail(const std::string& what) const {
        throw IoError(source_ + ": invalid JSON at byte " + std::to_string(pos_) + ": " + what);
    }
    void skipSpace() {
        while (pos_ < s_.size() &&
               (s_[pos_] == ' ' || s_[pos_] == '\n' || s_[pos_] == '\t' || s_[pos_] == '\r'))
            ++pos_;
    }
    bool consume(const char* word) {
        std::size_t n = 0;
        while (word[n]) ++n;
        if (s_.compare(pos_, n, word) != 0) return false;
        pos_ += n;
        return true;
    }
    JsonValue value() {
        skipSpace();
        if (pos_ >= s_.size()) fail("unexpected end");
        JsonValue v;
        const char c = s_[pos_];
        if (c == '{') {
            v.type = JsonValue::Type::Object;
            ++pos_;
            skipSpace();
            if (pos_ < s_.size() && s_[pos_] == '}') {
                ++pos_;
                return v;
            }
            while (true) {
                skipSpace();
                if (pos_ >= s_.size() || s_[pos_] != '"') fail("expected a member name");
                const std::string k = string();
                skipSpace();
                if (pos_ >= s_.size() || s_[pos_] != ':') fail("expected ':'");
                ++pos_;
                v.members[k] = value();
                skipSpace();
                if (pos_ < s_.size() && s_[pos_] == ',') {
                    ++pos_;
                    continue;
                }
                if (pos_ < s_.size() && s_[pos_] == '}') {
                    ++pos_;
                    return v;
                }
                fail("expected ',' or '}'");
            }
        }
        if (c == '[') {
            v.type = JsonValue::Type::Array;
            ++pos_;
            skipSpace();
            if (pos_ < s_.size() && s_[pos_] == ']') {
                ++pos_;
                return v;
            }
            while (true) {
                v.items.push_back(value());
                skipSpace();
                if (pos_ < s_.size() && s_[pos_] == ',') {
                    ++pos_;
                    continue;
                }
                if (pos_ < s_.size() && s_[pos_] == ']') {
                    ++pos_;
                    return v;
                }
                fail("expected ',' or ']'");
            }
        }
        if (c == '"') {
            v.type = JsonValue::Type::String;
            v.str = string();
            return v;
        }
        if (consume("null")) return v;
        if (consume("true")) {
            v.type = JsonValue::Type::Bool;
            v.boolean = true;
            return v;
        }
        if (consume("false")) {
            v.type = JsonValue::Type::Bool;
            return v;
        }
        // A number: the characters JSON's number grammar uses, read by the one rule every
        // reader of user text follows (rbpf/core/NumberText.h).
        std::size_t end = pos_;
        // (strchr finds the terminating NUL too, so a NUL byte is tested for first.)
        while (end < s_.size() && s_[end] != '\0' &&
               std::strchr("+-0123456789.eE", s_[end]) != nullptr)
            ++end;
        if (end == pos_) fail("unexpected character");
        const auto num = parseFinite(s_.substr(pos_, end - pos_));
        if (!num) fail("bad number '" + s_.substr(pos_, end - pos_) + "'");
        v.num = *num;
        v.type = JsonValue::Type::Number;
        pos_ = end;
        return v;
    }
    std::string string() {
        ++pos_;  // opening quote
        std::string out;
        while (pos_ < s_.size() && s_[pos_] != '"') {
            char c = s_[pos_++];
            if (c == '\\') {
                if (pos_ >= s_.size()) fail("unterminated escape");
                const char e = s_[pos_++];
                switch (e) {
                    case 'n':
                        c = '\n';
                        break;
                    case 't':
                        c = '\t';
                        break;
                    case 'r':
                        c = '\r';
                        break;
                    case 'b':
                        c = '\b';
                        break;
                    case 'f':
                        c = '\f';
                        break;
                    case 'u':
                        // Non-ASCII escapes are not needed for report.json: keep a placeholder.
                        if (pos_ + 4 > s_.size()) fail("short \\u escape");
                        pos_ += 4;
                        c = '?';
                        break;
                    default:
                        c = e;
                }
            }
            out += c;
        }
        if (pos_ >= s_.size()) fail("unterminated string");
        ++pos_;
        return out;
    }

    const std::string& s_;
    const std::string& source_;
    std::size_t pos_ = 0;
};

}  // namespace

const JsonValue& JsonValue::operator[](const std::string& key) const {
    static const JsonValue kNull;
    const auto it = members.find(key);
    return it == members.end() ? kNull : it->second;
}

double JsonValue::number() const {
    if (type == Type::Number) return num;
    if (type == Type::Bool) return boolean ? 1.0 : 0.0;
    return std::numeric_limits<double>::quiet_NaN();
}

JsonValue parseJson(const std::string& text, const std::string& source) {
    return Parser(text, source).document();
}

}  // namespace rbpf::bench
