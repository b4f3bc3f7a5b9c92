#pragma once
// SICK LMS2xx binary telegrams (RS-232/422), as MRPT 2.5.8's CSickLaserSerial frames them:
// STX 0x02, address (0x00 host to sensor, 0x80 sensor to host), length (u16 LE, bytes of
// command + data + status), command, data, CRC16 (u16 LE, the LMS2xx CRC over everything
// before it). The sensor acknowledges every host telegram with one byte, ACK 0x06 or NAK 0x15,
// before its reply. Pure functions and a byte-stream splitter; no I/O.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace rbpf::live::lms2xx {

using Bytes = std::vector<std::uint8_t>;

constexpr std::uint8_t kStx = 0x02;
constexpr std::uint8_t kAck = 0x06;
constexpr std::uint8_t kNak = 0x15;
constexpr std::uint8_t kHostAddress = 0x00;
constexpr std::uint8_t kSensorAddress = 0x80;
constexpr std::uint8_t kScanReply = 0xB0;  ///< continuous-mode scan data
/// CSickLaserSerial drops any frame longer than this (STX .. CRC), so 0.25 deg over 100 deg
/// (401 beams, 812 bytes) never reaches it; 361 beams (0.5 deg over 180 deg) do.
constexpr std::size_t kMrptMaxFrameBytes = 800;

/// The LMS2xx CRC16 (generator 0x8005, each step XORs in the current and previous byte).
std::uint16_t crc16(const std::uint8_t* data, std::size_t n);

/// A whole telegram: STX, `address`, length, `payload` (command first), CRC.
Bytes frame(std::uint8_t address, const Bytes& payload);

struct Frame {
    std::uint8_t address = 0;
    Bytes payload;  ///< command, data, (status in sensor replies)
};

/// Splits a byte stream into telegrams. Bytes before an STX, frames whose length exceeds
/// max_payload, and frames with a wrong CRC are dropped and counted; a partial frame waits
/// for more bytes.
class FrameSplitter {
   public:
    explicit FrameSplitter(std::size_t max_payload = 1024) : max_payload_(max_payload) {}
    void feed(const std::uint8_t* data, std::size_t n);
    std::optional<Frame> next();
    void clear();
    std::uint64_t garbage() const { return garbage_; }
    std::uint64_t badCrc() const { return bad_crc_; }

   private:
    std::size_t max_payload_;
    Bytes buf_;
    std::uint64_t garbage_ = 0, bad_crc_ = 0;
};

/// A continuous-mode scan (command 0xB0): ranges in the unit of the mode (cm, or mm when
/// `mm_mode`), low 13 (cm) or 15 (mm) bits, beams right to left.
struct ScanData {
    bool mm_mode = false;
    std::vector<std::uint16_t> ranges;
    std::uint8_t status = 0x10;
};
/// The payload: 0xB0, info word (beam count | 0x4000 in mm mode), ranges, status.
Bytes scanPayload(const ScanData& scan);
/// Inverse of scanPayload; nullopt for another command or an inconsistent length.
std::optional<ScanData> parseScanPayload(const Bytes& payload);

/// The largest range code of a mode (0x1FFF cm, 0x7FFF mm): MRPT reads it as 81.91 m /
/// 32.767 m, beyond its maxRange (81 / 32.7 m), so it marks the beam invalid (no return).
std::uint16_t overflowCode(bool mm_mode);
/// Metres to a range code (rounded); <= 0, non-finite or beyond the encodable range: overflow.
std::uint16_t encodeRange(double metres, bool mm_mode);

}  // namespace rbpf::live::lms2xx
