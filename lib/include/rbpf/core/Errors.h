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

/// The one line of an exception's what() worth showing a user: for MRPT's exceptions, whose
/// what() is a "==== MRPT exception ====" banner, a "Message:" line, the location and a call
/// stack, the text of the "Message:" line; for any other, its first line.
inline std::string mrptMessage(const std::string& what) {
    const std::size_t at = what.find("Message:");
    if (at == std::string::npos) return what.substr(0, what.find('\n'));
    std::size_t begin = at + 8;
    while (begin < what.size() && what[begin] == ' ') ++begin;
    return what.substr(begin, what.find('\n', begin) - begin);
}

}  // namespace rbpf
