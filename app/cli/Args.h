#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rbpf::cli {

/// A small command-line parser: positional arguments, `--flag`, `--key value` and
/// `--key=value`, repeatable keys. Unknown options are ConfigErrors naming the option.
class Args {
   public:
    /// `value_options`: options that take a value; `flag_options`: options that do not.
    Args(const std::vector<std::string>& argv, const std::vector<std::string>& value_options,
         const std::vector<std::string>& flag_options);

    bool flag(const std::string& name) const;
    std::optional<std::string> value(const std::string& name) const;  ///< last given
    std::vector<std::string> values(const std::string& name) const;   ///< every one given
    const std::vector<std::string>& positional() const { return positional_; }

    /// Value parsed as a number; ConfigError naming the option when it is not one.
    std::optional<long long> integer(const std::string& name) const;
    std::optional<double> real(const std::string& name) const;

   private:
    std::map<std::string, std::vector<std::string>> values_;
    std::vector<std::string> flags_;
    std::vector<std::string> positional_;
};

}  // namespace rbpf::cli
