#pragma once
// SICK CoLa-A (ASCII) wire helpers for the LMS1xx (HARDWARE.md 2.3): STX (0x02) ... ETX (0x03)
// framing, space-separated telegrams "<type> <name> <args...>", and the LMDscandata reply laid
// out field by field as MRPT 2.5.8's CLMS100Eth reads it (1-based tokens: 1 type, 2 name,
// 6 device status, 21 "DIST1", 26 beam count, then one hex range in mm per beam). Angles are
// SICK's 1/10000 degree, frequencies 1/100 Hz. Pure functions, no I/O; nothing throws.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rbpf::live::cola {

constexpr char kStx = 0x02;
constexpr char kEtx = 0x03;

/// STX + body + ETX.
std::string frame(const std::string& body);

/// Cuts a byte stream into frame bodies. Bytes before an STX are skipped (counted in
/// garbage()); a frame still missing its ETX stays pending until more bytes arrive; one longer
/// than max_body is dropped (its bytes counted as garbage) and the search restarts.
class FrameSplitter {
   public:
    explicit FrameSplitter(std::size_t max_body = 4096) : max_body_(max_body) {}
    void feed(const char* data, std::size_t n);
    void feed(const std::string& data) { feed(data.data(), data.size()); }
    /// The next complete body (without STX/ETX), if any.
    std::optional<std::string> next();
    std::size_t garbage() const { return garbage_; }
    std::size_t pending() const { return buffer_.size(); }  ///< bytes of an unfinished frame

   private:
    std::size_t max_body_;
    std::string buffer_;
    std::size_t garbage_ = 0;
};

/// A telegram: "sMN mLMPsetscancfg +2500 +1 ..." -> {"sMN", "mLMPsetscancfg", {"+2500", ...}}.
struct Telegram {
    std::string type;  ///< sRN, sWN, sMN, sEN (host); sRA, sWA, sAN, sEA, sSN, sFA (sensor)
    std::string name;
    std::vector<std::string> args;
};
/// nullopt when the body is empty, has fewer than two tokens (sFA has one: name is then ""),
/// or the type is not 3 printable letters.
std::optional<Telegram> parseTelegram(const std::string& body);

/// Scan area and resolution (mLMPsetscancfg). Defaults: 25 Hz, 0.25 deg, -45..225 deg.
struct ScanConfig {
    std::uint32_t frequency = 2500;   ///< 1/100 Hz
    std::uint32_t resolution = 2500;  ///< 1/10000 deg per beam
    std::int32_t start_angle = -450000;
    std::int32_t stop_angle = 2250000;
    /// Beams per scan: (stop - start) / resolution + 1 (0 if the area is empty or bad).
    std::size_t beams() const;
    double period() const { return frequency ? 100.0 / frequency : 0.0; }  ///< s
};
/// The arguments of "sMN mLMPsetscancfg <freq> <sectors> <res> <start> <stop>" (decimal,
/// optional sign, as MRPT sends them). nullopt on a wrong count, a non-number, freq or res 0,
/// or stop < start.
std::optional<ScanConfig> parseScanConfig(const Telegram& t);

/// Upper-case hex without leading zeros ("0" for 0); negatives as 32-bit two's complement.
std::string hex(std::uint32_t v);
std::string hexSigned(std::int32_t v);
/// Strict hex/decimal parse of a whole token; nullopt otherwise.
std::optional<std::uint32_t> parseHex(const std::string& token);
std::optional<std::int32_t> parseDecimal(const std::string& token);

/// One LMDscandata telegram (reply "sRA" to sRN, or "sSN" while sEN-subscribed).
struct ScanTelegram {
    std::string type = "sRA";
    std::uint32_t serial = 0x1234567;
    std::uint32_t device_status = 0;  ///< 0 ok, 1 error, 4 contamination
    std::uint32_t telegram_counter = 0;
    std::uint32_t scan_counter = 0;
    std::uint32_t time_since_startup_us = 0;
    std::uint32_t time_of_transmission_us = 0;
    ScanConfig config;
    std::vector<std::uint16_t> ranges_mm;  ///< 0: no echo
};
/// The telegram body (not framed). Ranges follow token 26; after them come the empty 8-bit
/// channel, position, name, comment, time and event blocks ("0 0 0 0 0 0").
std::string scanData(const ScanTelegram& s);
/// Inverse of scanData; nullopt on anything malformed (wrong name, short, bad hex, count
/// not matching).
std::optional<ScanTelegram> parseScanData(const std::string& body);

}  // namespace rbpf::live::cola
