#pragma once

#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

namespace rbpf::exporter {

/// A minimal streaming JSON writer (report.json, `rbpf eval --json`): objects, arrays, numbers,
/// booleans, strings and null. Non-finite numbers are written as null; strings are escaped.
/// Misuse (a value where a key is needed, unbalanced end calls) throws std::logic_error.
class JsonWriter {
   public:
    /// `indent` > 0 pretty-prints with that many spaces per level; 0 writes one line.
    explicit JsonWriter(int indent = 2);

    JsonWriter& beginObject();
    JsonWriter& endObject();
    JsonWriter& beginArray();
    JsonWriter& endArray();
    /// The next member's name; only inside an object, before each value.
    JsonWriter& key(const std::string& name);

    JsonWriter& value(
        double v);  ///< NaN and +-inf become null; otherwise enough digits to read back exactly
    JsonWriter& value(std::int64_t v);
    JsonWriter& value(std::uint64_t v);
    /// Any other integer type (int, unsigned, long long, size_t ...), written exactly.
    template <typename T,
              std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>, int> = 0>
    JsonWriter& value(T v) {
        if constexpr (std::is_signed_v<T>)
            return value(static_cast<std::int64_t>(v));
        else
            return value(static_cast<std::uint64_t>(v));
    }
    JsonWriter& value(bool v);
    JsonWriter& value(const std::string& v);
    JsonWriter& value(const char* v) { return value(std::string(v)); }
    JsonWriter& null();

    /// The document so far; complete once every begin has its end.
    const std::string& str() const { return out_; }
    bool complete() const { return stack_.empty() && wrote_root_; }

   private:
    enum class Scope { Object, Array };
    void beforeValue();
    void newline();
    void raw(const std::string& text);

    int indent_;
    std::string out_;
    std::vector<Scope> stack_;
    std::vector<bool> has_items_;
    bool key_pending_ = false;
    bool wrote_root_ = false;
};

/// `s` as a quoted JSON string literal (", \, control characters escaped; UTF-8 passed through).
std::string jsonQuote(const std::string& s);

}  // namespace rbpf::exporter
