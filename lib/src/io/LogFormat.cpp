#include <rbpf/io/LogFormat.h>

#include "GzStream.h"

#include <rbpf/core/Errors.h>

#include <algorithm>
#include <cctype>
#include <vector>

namespace rbpf::io {

std::string toString(LogFormat format) {
    switch (format) {
        case LogFormat::RawlogObservations:
            return "rawlog-obs";
        case LogFormat::RawlogSensoryFrames:
            return "rawlog-sf";
        case LogFormat::Carmen:
            return "carmen";
        case LogFormat::Unknown:
            break;
    }
    return "unknown";
}

namespace {

bool isText(const std::vector<unsigned char>& head) {
    return std::all_of(head.begin(), head.end(), [](unsigned char c) {
        return c == '\n' || c == '\r' || c == '\t' || (c >= 0x20 && c != 0x7f);
    });
}

/// The class name of MRPT's first serialized object, or "" when the bytes are not one.
/// New format: a byte 0x80|len then the name; old format: a little-endian uint32 length.
std::string mrptClassName(const std::vector<unsigned char>& head) {
    if (head.empty()) return {};
    std::size_t len = 0, start = 0;
    if (head[0] & 0x80) {
        len = head[0] & 0x7f;
        start = 1;
    } else if (head.size() >= 4 && head[1] == 0 && head[2] == 0 && head[3] == 0) {
        len = head[0];
        start = 4;
    }
    if (len < 2 || start + len > head.size()) return {};
    std::string name(head.begin() + static_cast<long>(start),
                     head.begin() + static_cast<long>(start + len));
    const bool ident = std::all_of(name.begin(), name.end(), [](unsigned char c) {
        return std::isalnum(c) || c == '_' || c == ':';
    });
    return ident && std::isalpha(static_cast<unsigned char>(name[0])) ? name : std::string();
}

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() &&
           std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(),
                      [](char a, char b) { return std::tolower(a) == std::tolower(b); });
}

}  // namespace

LogFormat detectLogFormat(const std::string& path) {
    detail::GzInputStream in(path);
    std::vector<unsigned char> head(4096);
    head.resize(in.readSome(head.data(), head.size()));
    if (head.empty()) throw IoError::at(path, 0, "empty file (no data after decompression)");
    if (isText(head)) return LogFormat::Carmen;
    const std::string cls = mrptClassName(head);
    if (!cls.empty()) {
        if (cls.find("CObservation") != std::string::npos) return LogFormat::RawlogObservations;
        return LogFormat::RawlogSensoryFrames;  // CSensoryFrame, CActionCollection, CRawlog
    }
    if (endsWith(path, ".rawlog") || endsWith(path, ".rawlog.gz"))
        throw IoError::at(path, 0, "not a readable MRPT rawlog (corrupt header)");
    throw IoError::at(path, 0, "unknown log format: neither CARMEN text nor an MRPT rawlog");
}

}  // namespace rbpf::io
