#include <rbpf/live/ScipProtocol.h>

#include <algorithm>

namespace rbpf::live::scip {

char checksum(const std::string& line) {
    unsigned sum = 0;
    for (const char c : line) sum += static_cast<unsigned char>(c);
    return static_cast<char>((sum & 0x3Fu) + 0x30u);
}

namespace {
std::string encodeGroups(std::uint32_t value, int groups) {
    std::string out(static_cast<std::size_t>(groups), '0');
    for (int g = groups - 1; g >= 0; --g) {
        out[static_cast<std::size_t>(g)] = static_cast<char>((value & 0x3Fu) + 0x30u);
        value >>= 6;
    }
    return out;
}

std::string field(const std::string& name_value) { return name_value + ";" + checksum(name_value); }
}  // namespace

std::string encode3(std::uint32_t value) { return encodeGroups(std::min(value, 0x3FFFFu), 3); }

std::string encode4(std::uint32_t value) { return encodeGroups(value & 0xFFFFFFu, 4); }

std::uint32_t decode(const std::string& text, std::size_t pos, std::size_t n) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < n && pos + i < text.size(); ++i)
        v = (v << 6) |
            (static_cast<std::uint32_t>(static_cast<unsigned char>(text[pos + i])) - 0x30u);
    return v;
}

std::string reply(const std::string& echo, const std::string& status,
                  const std::vector<std::string>& data_lines) {
    std::string out = echo + "\n" + status + checksum(status) + "\n";
    for (const auto& l : data_lines) out += l + "\n";
    return out + "\n";
}

std::string ppReply(const std::string& echo, const SensorModel& m) {
    const auto num = [](const char* name, std::uint32_t v) {
        return field(std::string(name) + ":" + std::to_string(v));
    };
    return reply(echo, "00",
                 {field("MODL:" + m.model), num("DMIN", m.dmin_mm), num("DMAX", m.dmax_mm),
                  num("ARES", m.ares), num("AMIN", m.amin), num("AMAX", m.amax),
                  num("AFRT", m.afrt), num("SCAN", m.scan_rpm)});
}

std::string vvReply(const std::string& echo) {
    return reply(echo, "00",
                 {field("VEND:RBPF Studio (simulated)"), field("PROD:SOKUIKI Sensor simulator"),
                  field("FIRM:1.0.0"), field("PROT:SCIP 2.0"), field("SERI:H0000001")});
}

std::string mdFrame(const std::string& echo, std::uint32_t timestamp_ms,
                    const std::vector<std::uint32_t>& ranges_mm) {
    const std::string ts = encode4(timestamp_ms);
    std::string out = echo + "\n99b\n" + ts + checksum(ts) + "\n";
    std::string data;
    data.reserve(ranges_mm.size() * 3);
    for (const auto r : ranges_mm) data += encode3(r);
    for (std::size_t i = 0; i < data.size(); i += 64) {
        const std::string block = data.substr(i, 64);
        out += block + checksum(block) + "\n";
    }
    return out + "\n";
}

}  // namespace rbpf::live::scip
