#include <rbpf/live/KobukiPacketParser.h>
#include <rbpf/live/KobukiProtocol.h>

namespace rbpf::live::kobuki {

void PacketParser::feed(const std::uint8_t* data, std::size_t n, const PayloadHandler& on_payload) {
    buffer_.insert(buffer_.end(), data, data + n);
    std::size_t at = 0;  // start of the unconsumed part of buffer_
    while (true) {
        // 1. Hunt for AA 55. A trailing lone AA may be the start of a header: keep it.
        std::size_t h = at;
        while (h + 1 < buffer_.size() && !(buffer_[h] == kHeader0 && buffer_[h + 1] == kHeader1))
            ++h;
        if (h + 1 >= buffer_.size()) {
            const bool keep_last = h < buffer_.size() && buffer_[h] == kHeader0;
            const std::size_t end = keep_last ? h : buffer_.size();
            stats_.discarded_bytes += end - at;
            at = end;
            break;
        }
        stats_.discarded_bytes += h - at;
        at = h;
        // 2. The LENGTH byte.
        if (at + 2 >= buffer_.size()) break;
        const std::size_t len = buffer_[at + 2];
        if (len < kMinPayload) {
            ++stats_.malformed;
            at += 1;  // resume the hunt after this AA
            continue;
        }
        // 3. LENGTH payload bytes and the checksum.
        const std::size_t total = 3 + len + 1;
        if (at + total > buffer_.size()) break;
        // 4. XOR of LENGTH .. CHECKSUM must be 0.
        if (xorBytes(buffer_.data() + at + 2, len + 2) != 0) {
            ++stats_.bad_checksums;
            at += 1;
            continue;
        }
        ++stats_.packets;
        if (on_payload) on_payload(buffer_.data() + at + 3, len);
        at += total;
    }
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(at));
}

}  // namespace rbpf::live::kobuki
