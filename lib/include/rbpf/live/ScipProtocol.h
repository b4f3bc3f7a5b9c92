#pragma once
// SCIP 2.0 wire helpers (HARDWARE.md 3.1, 3.4): line checksums, the 3- and 4-character
// encodings, and the sensor-side replies and MD data frames that MRPT's CHokuyoURG parses.
// Pure functions, no I/O.

#include <cstdint>
#include <string>
#include <vector>

namespace rbpf::live::scip {

/// The sum character of a line: (sum of its bytes & 0x3F) + 0x30.
char checksum(const std::string& line);
/// 18-bit value as 3 characters (6-bit groups, MSB first, + 0x30); values above 2^18-1 clamp.
std::string encode3(std::uint32_t value);
/// 24-bit value as 4 characters (used for timestamps); higher bits are dropped.
std::string encode4(std::uint32_t value);
/// Inverse of encode3/encode4 over `n` characters starting at `pos`.
std::uint32_t decode(const std::string& text, std::size_t pos, std::size_t n);

/// What PP reports (URG-04LX defaults: 20 mm to 5.6 m, 1024 steps per turn, 10 Hz).
struct SensorModel {
    std::string model = "URG-04LX";
    std::uint32_t dmin_mm = 20;
    std::uint32_t dmax_mm = 5600;
    std::uint32_t ares = 1024;  ///< steps per 360 degrees
    std::uint32_t amin = 44;    ///< first step
    std::uint32_t amax = 725;   ///< last step
    std::uint32_t afrt = 384;   ///< front step
    std::uint32_t scan_rpm = 600;
    double period() const { return 60.0 / scan_rpm; }  ///< seconds per scan
};

/// `<echo>\n<status><sum>\n` + one `<line><sum>\n` per data line + `\n`.
std::string reply(const std::string& echo, const std::string& status,
                  const std::vector<std::string>& data_lines = {});
/// PP and VV replies: `NAME:value;<sum>` lines, the sum over `NAME:value`.
std::string ppReply(const std::string& echo, const SensorModel& m);
std::string vvReply(const std::string& echo);
/// One MD data frame: echo, status 99, the 24-bit timestamp (ms), then the 3-character ranges
/// (mm) in lines of at most 64 characters, each with its sum, and the empty line.
std::string mdFrame(const std::string& echo, std::uint32_t timestamp_ms,
                    const std::vector<std::uint32_t>& ranges_mm);

}  // namespace rbpf::live::scip
