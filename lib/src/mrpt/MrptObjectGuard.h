#pragma once
// The stream MRPT deserializes a rawlog record from: the file's bytes as they are, checked on
// the way for objects MRPT 2.5.8 cannot read safely from a corrupt file. MRPT writes an object
// as 0x80 | (length of its class name), the name, one version byte, then its fields. Reading
// an odometry action, MRPT dereferences an object a corrupt file can leave empty or of another
// class, which crashes the program instead of throwing (found by the rawlog fuzz target,
// docs/RELIABILITY.md). It also dereferences, unchecked, an element of a sensory frame or an
// action collection that is not an observation or an action: so a sensory frame or an action
// collection anywhere but as a record of its own (or inside a CRawlog) is refused too, and so is
// an element of an action collection that is no action (MRPT copies it through an empty pointer,
// found by following the objects MRPT reads, followObjects()). When such
// a header passes, Read throws IoError naming the record, before MRPT reads on; MRPT wraps it in
// its own exception, so refusal() keeps the message.
#include "GzStream.h"

#include <mrpt/io/CStream.h>

#include <cstdint>
#include <string>
#include <vector>

namespace rbpf::io::detail {

class MrptObjectGuard : public mrpt::io::CStream {
   public:
    /// `record` (1-based) names the record in messages; `can_hold` is what the file can
    /// decompress to (bytes), the bound of any count a record gives.
    MrptObjectGuard(GzInputStream& in, std::size_t record, std::uint64_t can_hold)
        : in_(in), record_(record), can_hold_(can_hold) {}
    size_t Read(void* buffer, size_t count) override;
    size_t Write(const void*, size_t) override;
    uint64_t Seek(int64_t offset, TSeekOrigin origin = sFromBeginning) override;
    uint64_t getTotalBytesCount() const override { return in_.getTotalBytesCount(); }
    uint64_t getPosition() const override { return in_.getPosition(); }
    std::string getStreamDescription() const override { return in_.getStreamDescription(); }
    /// The message of the IoError Read threw, or "".
    const std::string& refusal() const { return refusal_; }

   private:
    void inspect(const char* data, std::size_t n);
    void followObjects(const char* data, std::size_t n);
    void checkContainers();
    void checkFirstElement(const std::string& container, std::size_t name_end);
    [[noreturn]] void refuse(const std::string& what);
    GzInputStream& in_;
    std::size_t record_;
    std::uint64_t can_hold_;
    std::string tail_;        ///< the last bytes read, for a header split across reads
    std::size_t erased_ = 0;  ///< bytes of the record before tail_
    std::string top_;         ///< the record's class (namespace stripped), once read
    /// The objects MRPT is inside, outermost first (namespace stripped), followed by the reads it
    /// makes: a header is a 1-byte read of 0x80 | n then a read of n name bytes, and an object
    /// ends with a 1-byte read of the end flag (0x88, which is also 0x80 | 8).
    std::vector<std::string> open_;
    std::size_t name_length_ = 0;  ///< the length the last 1-byte read announced, or 0
    bool maybe_end_ = false;       ///< the last read was the 1-byte 0x88
    std::string refusal_;
};

}  // namespace rbpf::io::detail
