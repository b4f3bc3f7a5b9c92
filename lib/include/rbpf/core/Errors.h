#pragma once

#include <stdexcept>
#include <string>

namespace rbpf {

/// Bad configuration or usage: names the key (or argument) at fault. CLI exit code 1.
class ConfigError : public std::runtime_error {
   public:
    explicit ConfigError(const std::string& what) : std::runtime_error(what) {}
};

/// Unreadable or invalid input: names the file and, where known, the line. CLI exit code 2.
class IoError : public std::runtime_error {
   public:
    explicit IoError(const std::string& what) : std::runtime_error(what) {}
    /// "file:line: message" (line omitted when 0).
    static IoError at(const std::string& file, std::size_t line, const std::string& message) {
        return IoError(file + (line ? ":" + std::to_string(line) : std::string()) + ": " + message);
    }
};

/// A failure while running (a plugin that cannot be created, an engine error). CLI exit code 3.
class RuntimeError : public std::runtime_error {
   public:
    explicit RuntimeError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace rbpf
