#include <rbpf/core/BinaryStream.h>

#include <rbpf/core/Errors.h>

#include <cstring>
#include <utility>

namespace rbpf {

namespace {

template <typename T>
void putLittleEndian(std::string& out, T v) {
    for (std::size_t i = 0; i < sizeof(T); ++i)
        out.push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
}

template <typename T>
T getLittleEndian(const char* p) {
    T v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i)
        v |= static_cast<T>(static_cast<unsigned char>(p[i])) << (8 * i);
    return v;
}

}  // namespace

void BinaryWriter::u32(std::uint32_t v) { putLittleEndian(data_, v); }

void BinaryWriter::u64(std::uint64_t v) { putLittleEndian(data_, v); }

void BinaryWriter::f64(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    u64(bits);
}

void BinaryWriter::str(const std::string& s) {
    u64(s.size());
    data_.append(s);
}

void BinaryWriter::bytes(const void* p, std::size_t n) {
    data_.append(static_cast<const char*>(p), n);
}

BinaryReader::BinaryReader(const std::string& data, std::string name)
    : data_(data), name_(std::move(name)) {}

void BinaryReader::fail(const std::string& what) const {
    throw IoError(name_ + ": corrupt at byte " + std::to_string(at_) + ": " + what);
}

const char* BinaryReader::take(std::size_t n) {
    if (n > left()) fail("it ends " + std::to_string(n - left()) + " bytes early");
    const char* p = data_.data() + at_;
    at_ += n;
    return p;
}

std::uint8_t BinaryReader::u8() { return static_cast<std::uint8_t>(*take(1)); }

std::uint32_t BinaryReader::u32() { return getLittleEndian<std::uint32_t>(take(4)); }

std::uint64_t BinaryReader::u64() { return getLittleEndian<std::uint64_t>(take(8)); }

double BinaryReader::f64() {
    const std::uint64_t bits = u64();
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
}

bool BinaryReader::boolean() {
    const std::uint8_t b = u8();
    if (b > 1) fail("a flag is " + std::to_string(b) + ", not 0 or 1");
    return b == 1;
}

std::string BinaryReader::str() {
    const std::size_t n = count(1);
    const char* p = take(n);
    return std::string(p, n);
}

void BinaryReader::bytes(void* p, std::size_t n) { std::memcpy(p, take(n), n); }

std::size_t BinaryReader::count(std::size_t item_bytes) {
    const std::uint64_t n = u64();
    if (item_bytes > 0 && n > left() / item_bytes)
        fail("a count of " + std::to_string(n) + " is more than the " + std::to_string(left()) +
             " bytes left can hold");
    return static_cast<std::size_t>(n);
}

}  // namespace rbpf
