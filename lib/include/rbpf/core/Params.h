#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace rbpf {

/// One parameter value: bool, integer, real or text (enums are text).
using ParamValue = std::variant<bool, std::int64_t, double, std::string>;

/// A declared parameter of a filter: what `rbpf filters` lists and the GUI builds forms from.
struct ParamSpec {
    enum class Type { Bool, Int, Double, String, Enum };
    std::string name;
    Type type = Type::Double;
    ParamValue default_value;
    double min = -1e300;  ///< inclusive bounds for Int/Double
    double max = 1e300;
    std::vector<std::string> choices;  ///< allowed values for Enum
    std::string description;

    // Builders for spec lists.
    static ParamSpec real(const std::string& name, double def, double lo, double hi,
                          const std::string& description);
    static ParamSpec integer(const std::string& name, std::int64_t def, double lo, double hi,
                             const std::string& description);
    static ParamSpec flag(const std::string& name, bool def, const std::string& description);
    static ParamSpec text(const std::string& name, const std::string& def,
                          const std::string& description);
    static ParamSpec choice(const std::string& name, const std::string& def,
                            std::vector<std::string> choices, const std::string& description);
};

/// Parameter values by name, always complete and validated against a spec list.
class ParamSet {
   public:
    ParamSet() = default;
    /// All defaults of `specs`.
    explicit ParamSet(const std::vector<ParamSpec>& specs);

    /// Sets `name` from text ("0.5", "true", "mode_p"), checked against its spec.
    /// Throws ConfigError naming `key_path` (e.g. "filter.params.alpha") when the name is
    /// unknown, the text does not parse as the type, or the value is out of range.
    void setFromText(const std::string& name, const std::string& text, const std::string& key_path);

    bool getBool(const std::string& name) const;
    std::int64_t getInt(const std::string& name) const;
    double getDouble(const std::string& name) const;  ///< also accepts Int values
    const std::string& getString(const std::string& name) const;

    const std::vector<ParamSpec>& specs() const { return specs_; }
    const std::map<std::string, ParamValue>& values() const { return values_; }

   private:
    const ParamSpec& spec(const std::string& name, const std::string& key_path) const;
    std::vector<ParamSpec> specs_;
    std::map<std::string, ParamValue> values_;
};

/// Text form of a value, as written in YAML and listed by `rbpf filters`; a double in the fewest
/// digits that read back as the same double (formatExact).
std::string toText(const ParamValue& v);

/// Splits a `--set key=value` assignment at its first '='. Throws ConfigError
/// "--set '<assignment>': expected key=value" when there is no '=' or nothing before it.
std::pair<std::string, std::string> splitAssignment(const std::string& assignment);

}  // namespace rbpf
