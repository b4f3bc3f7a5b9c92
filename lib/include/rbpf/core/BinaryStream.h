#pragma once

// The byte layout of the files the project writes for itself (session files, run/SessionFile.h):
// little-endian integers, doubles as their IEEE-754 bits (so a value reads back bit for bit),
// strings and arrays prefixed with their length. The reader checks every length against the
// bytes left, so a corrupt or truncated file is an IoError naming it and the byte offset, never
// an allocation the file could not fill.

#include <cstddef>
#include <cstdint>
#include <string>

namespace rbpf {

class BinaryWriter {
   public:
    void u8(std::uint8_t v) { data_.push_back(static_cast<char>(v)); }
    void u32(std::uint32_t v);
    void u64(std::uint64_t v);
    void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
    void f64(double v);
    void boolean(bool v) { u8(v ? 1 : 0); }
    void str(const std::string& s);
    /// `n` raw bytes (their count is the caller's to write).
    void bytes(const void* p, std::size_t n);

    const std::string& data() const { return data_; }
    std::string take() { return std::move(data_); }

   private:
    std::string data_;
};

class BinaryReader {
   public:
    /// Reads `data` (not copied: it must outlive the reader); `name` is what messages call it
    /// ("<file>: session data").
    BinaryReader(const std::string& data, std::string name);

    std::uint8_t u8();
    std::uint32_t u32();
    std::uint64_t u64();
    std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
    double f64();
    /// A byte that must be 0 or 1.
    bool boolean();
    std::string str();
    void bytes(void* p, std::size_t n);
    /// A count of items of at least `item_bytes` bytes each that follow: IoError when the bytes
    /// left cannot hold them.
    std::size_t count(std::size_t item_bytes);

    std::size_t offset() const { return at_; }
    std::size_t left() const { return data_.size() - at_; }
    /// IoError "<name>: corrupt at byte <offset>: <what>".
    [[noreturn]] void fail(const std::string& what) const;

   private:
    const char* take(std::size_t n);

    const std::string& data_;
    std::string name_;
    std::size_t at_ = 0;
};

}  // namespace rbpf
