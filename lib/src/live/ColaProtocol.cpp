#include <rbpf/live/ColaProtocol.h>

#include <cctype>
#include <cstdio>
#include <limits>
#include <sstream>

namespace rbpf::live::cola {

namespace {
std::vector<std::string> tokens(const std::string& body) {
    std::vector<std::string> out;
    std::istringstream in(body);
    std::string t;
    while (in >> t) out.push_back(t);
    return out;
}
}  // namespace

std::string frame(const std::string& body) { return kStx + body + kEtx; }

void FrameSplitter::feed(const char* data, std::size_t n) { buffer_.append(data, n); }

std::optional<std::string> FrameSplitter::next() {
    while (!buffer_.empty()) {
        const auto stx = buffer_.find(kStx);
        if (stx == std::string::npos) {
            garbage_ += buffer_.size();
            buffer_.clear();
            return std::nullopt;
        }
        garbage_ += stx;
        buffer_.erase(0, stx);
        // A second STX before the ETX means the first frame was cut: resynchronise there.
        const auto etx = buffer_.find(kEtx, 1);
        const auto restart = buffer_.find(kStx, 1);
        if (restart != std::string::npos && (etx == std::string::npos || restart < etx)) {
            garbage_ += restart;
            buffer_.erase(0, restart);
            continue;
        }
        if (etx == std::string::npos) {
            if (buffer_.size() - 1 > max_body_) {  // runaway frame: drop it
                garbage_ += buffer_.size();
                buffer_.clear();
            }
            return std::nullopt;
        }
        std::string body = buffer_.substr(1, etx - 1);
        buffer_.erase(0, etx + 1);
        if (body.size() > max_body_) {
            garbage_ += body.size() + 2;
            continue;
        }
        return body;
    }
    return std::nullopt;
}

std::optional<Telegram> parseTelegram(const std::string& body) {
    auto t = tokens(body);
    if (t.empty() || t[0].size() != 3) return std::nullopt;
    for (const char c : t[0])
        if (!std::isalpha(static_cast<unsigned char>(c))) return std::nullopt;
    Telegram out;
    out.type = t[0];
    if (t.size() < 2) {
        if (out.type != "sFA") return std::nullopt;
        return out;
    }
    out.name = t[1];
    out.args.assign(t.begin() + 2, t.end());
    return out;
}

std::size_t ScanConfig::beams() const {
    if (resolution == 0 || stop_angle < start_angle) return 0;
    const auto span = static_cast<std::int64_t>(stop_angle) - start_angle;
    return static_cast<std::size_t>(span / resolution) + 1;
}

std::optional<ScanConfig> parseScanConfig(const Telegram& t) {
    if (t.name != "mLMPsetscancfg" || t.args.size() != 5) return std::nullopt;
    std::int32_t v[5];
    for (int i = 0; i < 5; ++i) {
        const auto d = parseDecimal(t.args[i]);
        if (!d) return std::nullopt;
        v[i] = *d;
    }
    if (v[0] <= 0 || v[2] <= 0 || v[4] < v[3]) return std::nullopt;
    ScanConfig c;
    c.frequency = static_cast<std::uint32_t>(v[0]);
    c.resolution = static_cast<std::uint32_t>(v[2]);
    c.start_angle = v[3];
    c.stop_angle = v[4];
    return c;
}

std::string hex(std::uint32_t v) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%X", v);
    return buf;
}

std::string hexSigned(std::int32_t v) { return hex(static_cast<std::uint32_t>(v)); }

std::optional<std::uint32_t> parseHex(const std::string& token) {
    if (token.empty() || token.size() > 8) return std::nullopt;
    std::uint32_t v = 0;
    for (const char c : token) {
        if (!std::isxdigit(static_cast<unsigned char>(c))) return std::nullopt;
        const int d = std::isdigit(static_cast<unsigned char>(c))
                          ? c - '0'
                          : std::toupper(static_cast<unsigned char>(c)) - 'A' + 10;
        v = v * 16 + static_cast<std::uint32_t>(d);
    }
    return v;
}

std::optional<std::int32_t> parseDecimal(const std::string& token) {
    std::size_t i = 0;
    bool negative = false;
    if (!token.empty() && (token[0] == '+' || token[0] == '-')) {
        negative = token[0] == '-';
        i = 1;
    }
    if (i == token.size() || token.size() - i > 10) return std::nullopt;
    std::int64_t v = 0;
    for (; i < token.size(); ++i) {
        if (!std::isdigit(static_cast<unsigned char>(token[i]))) return std::nullopt;
        v = v * 10 + (token[i] - '0');
    }
    if (negative) v = -v;
    if (v < std::numeric_limits<std::int32_t>::min() ||
        v > std::numeric_limits<std::int32_t>::max())
        return std::nullopt;
    return static_cast<std::int32_t>(v);
}

// Field order of the LMDscandata telegram (HARDWARE.md 2.3); the token numbers in comments are
// the ones CLMS100Eth::decodeScan switches on.
std::string scanData(const ScanTelegram& s) {
    const std::size_t n = s.ranges_mm.size();
    std::ostringstream o;
    o << s.type << " LMDscandata 1 1 " << hex(s.serial)  // 1-5
      << ' ' << hex(s.device_status) << " 0 "            // 6-7 device status
      << hex(s.telegram_counter) << ' ' << hex(s.scan_counter) << ' '
      << hex(s.time_since_startup_us) << ' ' << hex(s.time_of_transmission_us)  // 8-11
      << " 0 0 0 0 0 "                   // 12-16 inputs, outputs, reserved
      << hex(s.config.frequency) << ' '  // 17 scan frequency
      << hex(static_cast<std::uint32_t>(n * s.config.frequency / 10000))  // 18 meas. freq
      << " 0 1 DIST1 3F800000 00000000 "  // 19-23 encoders, 1 channel, scale
      << hexSigned(s.config.start_angle) << ' ' << hex(s.config.resolution) << ' '  // 24-25
      << hex(static_cast<std::uint32_t>(n));                                        // 26 count
    for (const auto r : s.ranges_mm) o << ' ' << hex(r);
    o << " 0 0 0 0 0 0";  // 8-bit channels, position, name, comment, time, event
    return o.str();
}

std::optional<ScanTelegram> parseScanData(const std::string& body) {
    const auto t = tokens(body);
    if (t.size() < 26 || t[1] != "LMDscandata" || t[20] != "DIST1") return std::nullopt;
    const auto field = [&](std::size_t token) { return parseHex(t[token - 1]); };
    ScanTelegram s;
    s.type = t[0];
    const auto serial = field(5), status = field(6), tc = field(8), sc = field(9), tsu = field(10),
               tot = field(11), freq = field(17), start = field(24), step = field(25),
               count = field(26);
    if (!serial || !status || !tc || !sc || !tsu || !tot || !freq || !start || !step || !count)
        return std::nullopt;
    if (t.size() < 26 + static_cast<std::size_t>(*count)) return std::nullopt;
    s.serial = *serial;
    s.device_status = *status;
    s.telegram_counter = *tc;
    s.scan_counter = *sc;
    s.time_since_startup_us = *tsu;
    s.time_of_transmission_us = *tot;
    s.config.frequency = *freq;
    s.config.resolution = *step;
    s.config.start_angle = static_cast<std::int32_t>(*start);
    s.config.stop_angle =
        static_cast<std::int32_t>(static_cast<std::int64_t>(s.config.start_angle) +
                                  static_cast<std::int64_t>(*step) * (*count ? *count - 1 : 0));
    s.ranges_mm.reserve(*count);
    for (std::uint32_t i = 0; i < *count; ++i) {
        const auto r = parseHex(t[26 + i]);
        if (!r || *r > 0xFFFF) return std::nullopt;
        s.ranges_mm.push_back(static_cast<std::uint16_t>(*r));
    }
    return s;
}

}  // namespace rbpf::live::cola
