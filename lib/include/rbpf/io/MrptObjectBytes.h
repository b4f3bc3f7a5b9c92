#pragma once

// MRPT 2.5's binary serialization (what its CArchive writes: rawlogs, .gridmap, .simplemap)
// written without MRPT, so a process that exports a map never loads mrpt-obs or mrpt-maps. The
// format: every value little-endian, floats and doubles as their IEEE-754 bits, bools as one
// byte 0/1, strings and arrays after their uint32 length; an object is a header (one byte
// 0x80 | length of the class name, the name with its namespace, one byte of version), its
// fields, and the end marker 0x88. An object inside another (a CPose3D in a scan) is written
// whole, header to end marker.

#include <rbpf/io/Scan.h>
#include <rbpf/io/Step.h>
#include <rbpf/map/GridCells.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace rbpf::io {

/// Appends values to `out` as MRPT's CArchive writes them.
class MrptArchiveWriter {
   public:
    explicit MrptArchiveWriter(ObjectBytes& out) : out_(out) {}

    void u8(std::uint8_t v) { out_.push_back(v); }
    void u16(std::uint16_t v);
    void u32(std::uint32_t v);
    void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
    void u64(std::uint64_t v);
    void f32(float v);
    void f64(double v);
    void boolean(bool v) { u8(v ? 1 : 0); }
    /// uint32 length, then the characters (no terminator).
    void str(const std::string& s);
    /// uint32 count, then the floats (MRPT's std::vector<float>).
    void floats(const std::vector<float>& v);
    /// `n` raw bytes (their count is the caller's to write).
    void bytes(const void* p, std::size_t n);

    /// An object's header: `class_name` as MRPT registers it ("mrpt::poses::CPose3D"), then
    /// `version`. RuntimeError for a name MRPT's reader would refuse (empty, over 120 chars).
    void beginObject(const std::string& class_name, std::uint8_t version);
    /// An object's end marker.
    void endObject() { u8(kEndOfObject); }

    /// The byte MRPT writes after every object's fields.
    static constexpr std::uint8_t kEndOfObject = 0x88;

   private:
    ObjectBytes& out_;
};

/// MRPT's timestamp of `seconds` since 1970 (100 ns ticks since 1601) as mrpt::Clock::fromDouble
/// computes it on x86-64, wrap-around included: times before 1970 are right, NaN and times past
/// the year 30828 come out as Debian's MRPT build makes them.
std::uint64_t mrptTimestamp(double seconds);

/// The bytes `archive << *makeObservation(scan, label)` writes (rbpf/mrpt/Observations.h): a
/// whole mrpt::obs::CObservation2DRangeScan object, version 7.
ObjectBytes scanObjectBytes(const Scan& scan, const std::string& label);

/// The bytes `archive << grid` writes for an mrpt::maps::COccupancyGridMap2D with `grid`'s
/// geometry and cells and MRPT's default insertion and likelihood options (version 6, 8-bit
/// cells). RuntimeError when `grid` has no cells (MRPT cannot write one) or its cells do not
/// number size_x * size_y.
ObjectBytes gridObjectBytes(const map::GridCells& grid);

/// The bytes `archive << CPose3D(x, y, 0, yaw, 0, 0)` writes: a whole mrpt::poses::CPose3D.
void writePose3D(MrptArchiveWriter& out, double x, double y, double yaw);

}  // namespace rbpf::io
