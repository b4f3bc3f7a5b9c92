#pragma once
// Streaming receiver for Kobuki frames (HARDWARE.md 1.2): hunts for AA 55, reads LENGTH and
// LENGTH+1 bytes, checks the XOR. Any byte sequence is accepted; after a bad checksum or an
// impossible LENGTH it resumes the hunt one byte after the rejected header, so a real frame
// hidden inside garbage is still found. Not thread-safe (one reader).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace rbpf::live::kobuki {

struct ParserStats {
    std::uint64_t packets = 0;          ///< frames with a valid checksum
    std::uint64_t bad_checksums = 0;    ///< complete frames whose XOR was not 0
    std::uint64_t malformed = 0;        ///< headers followed by LENGTH < 3
    std::uint64_t discarded_bytes = 0;  ///< bytes skipped while hunting for a header
};

class PacketParser {
   public:
    /// Called with the payload (no header, LENGTH or checksum) of each valid frame.
    using PayloadHandler = std::function<void(const std::uint8_t* payload, std::size_t n)>;

    /// Consumes `n` bytes; calls `on_payload` for each frame they complete, in order.
    /// Incomplete trailing bytes are kept for the next call.
    void feed(const std::uint8_t* data, std::size_t n, const PayloadHandler& on_payload);

    /// Forgets buffered bytes (e.g. after the port was reopened); keeps the statistics.
    void clear() { buffer_.clear(); }

    const ParserStats& stats() const { return stats_; }
    std::size_t buffered() const { return buffer_.size(); }

   private:
    std::vector<std::uint8_t> buffer_;
    ParserStats stats_;
};

}  // namespace rbpf::live::kobuki
