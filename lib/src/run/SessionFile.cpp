#include <rbpf/run/SessionFile.h>

#include <rbpf/core/BinaryStream.h>
#include <rbpf/core/Errors.h>

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

namespace rbpf::run {

namespace {

constexpr char kMagic[] = "RBPF-SESSION\n";
constexpr std::size_t kMagicBytes = sizeof kMagic - 1;
constexpr std::uint32_t kEndTag = 0x2E444E45;  // "END."
/// Larger than any filter state this machine could hold: a file that decompresses beyond it
/// is refused before it takes the memory.
constexpr std::size_t kMaxBytes = std::size_t{16} << 30;

void writeStats(BinaryWriter& out, const filter::StepStats& s) {
    out.u64(s.index);
    out.f64(s.timestamp);
    out.u64(s.particles);
    out.f64(s.n_eff);
    out.f64(s.tempering);
    out.boolean(s.resampled);
    out.u64(s.match_failures);
    out.u64(s.distinct_ancestors);
    out.f64(s.ms);
    out.f64(s.best_pose.x);
    out.f64(s.best_pose.y);
    out.f64(s.best_pose.theta);
    out.u32(s.flags);
    out.u64(s.diagnostics.size());
    for (const auto& d : s.diagnostics) {
        out.str(d.name);
        out.f64(d.value);
        out.u8(static_cast<std::uint8_t>(d.kind));
    }
}

filter::StepStats readStats(BinaryReader& in) {
    filter::StepStats s;
    s.index = in.u64();
    s.timestamp = in.f64();
    s.particles = in.u64();
    s.n_eff = in.f64();
    s.tempering = in.f64();
    s.resampled = in.boolean();
    s.match_failures = in.u64();
    s.distinct_ancestors = in.u64();
    s.ms = in.f64();
    s.best_pose.x = in.f64();
    s.best_pose.y = in.f64();
    s.best_pose.theta = in.f64();
    s.flags = in.u32();
    s.diagnostics.resize(in.count(8 + 8 + 1));
    for (auto& d : s.diagnostics) {
        d.name = in.str();
        d.value = in.f64();
        const std::uint8_t kind = in.u8();
        if (kind > static_cast<std::uint8_t>(filter::Diagnostic::Kind::Event))
            in.fail("a diagnostic kind of " + std::to_string(kind));
        d.kind = static_cast<filter::Diagnostic::Kind>(kind);
    }
    return s;
}

constexpr std::size_t kMinStatsBytes = 12 * 8 + 1 + 4 + 8;

}  // namespace

std::string sessionFileBytes(const SessionFile& f) {
    BinaryWriter out;
    out.bytes(kMagic, kMagicBytes);
    out.u32(f.format);
    out.str(f.rbpf_version);
    out.str(f.filter);
    out.u64(f.particles);
    out.u64(f.seed);
    out.str(f.config_yaml);
    out.str(f.reference);
    out.str(f.input);
    out.u64(f.steps.size());
    for (const auto& s : f.steps) writeStats(out, s);
    out.str(f.engine_state);
    out.u32(kEndTag);
    return out.take();
}

namespace {

SessionFile decode(const std::string& data, const std::string& path) {
    if (data.size() < kMagicBytes || data.compare(0, kMagicBytes, kMagic) != 0)
        throw IoError(path + ": not an rbpf session file");
    BinaryReader in(data, path);
    std::string magic(kMagicBytes, '\0');
    in.bytes(magic.data(), kMagicBytes);
    SessionFile f;
    f.format = in.u32();
    f.rbpf_version = in.str();
    if (f.format != SessionFile::kFormat)
        throw IoError(path + ": a session file of format " + std::to_string(f.format) +
                      " (written by rbpf " + f.rbpf_version +
                      "); this rbpf (" RBPF_VERSION ") reads format " +
                      std::to_string(SessionFile::kFormat));
    f.filter = in.str();
    f.particles = in.u64();
    f.seed = in.u64();
    f.config_yaml = in.str();
    f.reference = in.str();
    f.input = in.str();
    f.steps.resize(in.count(kMinStatsBytes));
    for (auto& s : f.steps) s = readStats(in);
    f.engine_state = in.str();
    if (in.u32() != kEndTag) in.fail("no end mark after the filter state");
    if (in.left() != 0) in.fail(std::to_string(in.left()) + " bytes after the end mark");
    return f;
}

std::string zlibError(gzFile gz) {
    int code = 0;
    const char* message = gzerror(gz, &code);
    if (code == Z_ERRNO) return std::strerror(errno);
    return message ? message : "unknown zlib error";
}

}  // namespace

void writeSessionFile(const std::string& path, const SessionFile& file) {
    const std::string data = sessionFileBytes(file);
    const std::string part = path + ".part";
    gzFile gz = gzopen(part.c_str(), "wb1");  // fast: tiles compress well at any level
    if (!gz) throw IoError(path + ": cannot write the session file (" + std::strerror(errno) + ")");
    std::size_t at = 0;
    while (at < data.size()) {
        const unsigned n = static_cast<unsigned>(std::min<std::size_t>(data.size() - at, 1u << 30));
        if (gzwrite(gz, data.data() + at, n) != static_cast<int>(n)) {
            const std::string why = zlibError(gz);
            gzclose(gz);
            std::remove(part.c_str());
            throw IoError(path + ": cannot write the session file (" + why + ")");
        }
        at += n;
    }
    if (gzclose(gz) != Z_OK) {
        std::remove(part.c_str());
        throw IoError(path + ": cannot write the session file (closing it failed)");
    }
    std::error_code ec;
    std::filesystem::rename(part, path, ec);
    if (ec) {
        std::remove(part.c_str());
        throw IoError(path + ": cannot write the session file (" + ec.message() + ")");
    }
}

SessionFile readSessionFile(const std::string& path) {
    if (std::filesystem::is_directory(path)) throw IoError(path + ": a folder, not a session file");
    gzFile gz = gzopen(path.c_str(), "rb");
    if (!gz) throw IoError(path + ": cannot open the session file (" + std::strerror(errno) + ")");
    std::string data;
    char buffer[1 << 16];
    for (;;) {
        const int n = gzread(gz, buffer, sizeof buffer);
        if (n < 0) {
            const std::string why = zlibError(gz);
            gzclose(gz);
            throw IoError(path + ": the session file is corrupt or cut short (" + why + ")");
        }
        if (n == 0) {
            int code = Z_OK;
            gzerror(gz, &code);
            if (code == Z_BUF_ERROR) {  // the input ended inside the gzip stream
                gzclose(gz);
                throw IoError(path + ": the session file is cut short (after " +
                              std::to_string(data.size()) + " bytes of its data)");
            }
            break;
        }
        if (data.size() + static_cast<std::size_t>(n) > kMaxBytes) {
            gzclose(gz);
            throw IoError(path + ": decompresses to more than any session holds: not a session");
        }
        data.append(buffer, static_cast<std::size_t>(n));
    }
    gzclose(gz);
    return decode(data, path);
}

}  // namespace rbpf::run
