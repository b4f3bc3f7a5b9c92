#include <rbpf/live/Lms2xxProtocol.h>

#include <algorithm>
#include <cmath>

namespace rbpf::live::lms2xx {

std::uint16_t crc16(const std::uint8_t* data, std::size_t n) {
    // Shift left, fold in the generator on carry, then XOR the 16-bit word formed by the
    // previous byte (high) and the current one (low): the LMS2xx telegram manual's scheme.
    std::uint16_t crc = 0;
    std::uint8_t previous = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const bool carry = (crc & 0x8000u) != 0;
        crc = static_cast<std::uint16_t>(crc << 1);
        if (carry) crc ^= 0x8005u;
        crc ^= static_cast<std::uint16_t>((previous << 8) | data[i]);
        previous = data[i];
    }
    return crc;
}

Bytes frame(std::uint8_t address, const Bytes& payload) {
    Bytes out;
    out.reserve(payload.size() + 6);
    out.push_back(kStx);
    out.push_back(address);
    out.push_back(static_cast<std::uint8_t>(payload.size() & 0xFF));
    out.push_back(static_cast<std::uint8_t>(payload.size() >> 8));
    out.insert(out.end(), payload.begin(), payload.end());
    const std::uint16_t crc = crc16(out.data(), out.size());
    out.push_back(static_cast<std::uint8_t>(crc & 0xFF));
    out.push_back(static_cast<std::uint8_t>(crc >> 8));
    return out;
}

void FrameSplitter::feed(const std::uint8_t* data, std::size_t n) {
    buf_.insert(buf_.end(), data, data + n);
}

void FrameSplitter::clear() { buf_.clear(); }

std::optional<Frame> FrameSplitter::next() {
    while (!buf_.empty()) {
        if (buf_[0] != kStx) {
            const auto stx = std::find(buf_.begin(), buf_.end(), kStx);
            garbage_ += static_cast<std::uint64_t>(stx - buf_.begin());
            buf_.erase(buf_.begin(), stx);
            continue;
        }
        if (buf_.size() < 4) return std::nullopt;
        const std::size_t len = buf_[2] | (static_cast<std::size_t>(buf_[3]) << 8);
        if (len == 0 || len > max_payload_) {  // not a real header: resync after this STX
            ++garbage_;
            buf_.erase(buf_.begin());
            continue;
        }
        if (buf_.size() < len + 6) return std::nullopt;
        const std::uint16_t crc = crc16(buf_.data(), len + 4);
        const std::uint16_t got = static_cast<std::uint16_t>(buf_[len + 4] | (buf_[len + 5] << 8));
        if (crc != got) {
            ++bad_crc_;
            buf_.erase(buf_.begin());  // the STX may have been noise: resync after it
            continue;
        }
        Frame f;
        f.address = buf_[1];
        f.payload.assign(buf_.begin() + 4, buf_.begin() + 4 + static_cast<std::ptrdiff_t>(len));
        buf_.erase(buf_.begin(), buf_.begin() + 6 + static_cast<std::ptrdiff_t>(len));
        return f;
    }
    return std::nullopt;
}

Bytes scanPayload(const ScanData& scan) {
    Bytes p;
    p.reserve(4 + 2 * scan.ranges.size());
    p.push_back(kScanReply);
    const std::uint16_t info =
        static_cast<std::uint16_t>((scan.ranges.size() & 0x01FF) | (scan.mm_mode ? 0x4000 : 0));
    p.push_back(static_cast<std::uint8_t>(info & 0xFF));
    p.push_back(static_cast<std::uint8_t>(info >> 8));
    for (const std::uint16_t r : scan.ranges) {
        p.push_back(static_cast<std::uint8_t>(r & 0xFF));
        p.push_back(static_cast<std::uint8_t>(r >> 8));
    }
    p.push_back(scan.status);
    return p;
}

std::optional<ScanData> parseScanPayload(const Bytes& payload) {
    if (payload.size() < 4 || payload[0] != kScanReply) return std::nullopt;
    const std::uint16_t info = static_cast<std::uint16_t>(payload[1] | (payload[2] << 8));
    const std::size_t n = info & 0x01FF;
    if (payload.size() != 4 + 2 * n) return std::nullopt;
    ScanData s;
    s.mm_mode = (info & 0xC000) != 0;
    const std::uint16_t mask = s.mm_mode ? 0x7FFF : 0x1FFF;
    s.ranges.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        s.ranges[i] =
            static_cast<std::uint16_t>((payload[3 + 2 * i] | (payload[4 + 2 * i] << 8)) & mask);
    s.status = payload.back();
    return s;
}

std::uint16_t overflowCode(bool mm_mode) { return mm_mode ? 0x7FFF : 0x1FFF; }

std::uint16_t encodeRange(double metres, bool mm_mode) {
    const std::uint16_t top = overflowCode(mm_mode);
    if (!std::isfinite(metres) || metres <= 0.0) return top;
    const double code = std::round(metres * (mm_mode ? 1000.0 : 100.0));
    if (code >= top) return top;
    return static_cast<std::uint16_t>(code);
}

}  // namespace rbpf::live::lms2xx
