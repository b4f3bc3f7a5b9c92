#include "MrptObjectGuard.h"

#include <rbpf/core/Errors.h>

#include <algorithm>
#include <cctype>

namespace rbpf::io::detail {

namespace {

// MRPT finds a class by its full name or, failing that, by the part after the last "::"
// (internal_class_registry.cpp, for old datasets): so "mrpt::obc::CActionRobotMovement2D" reads
// as the action too. Classes are recognised here the same way.
const std::string kAction = "CActionRobotMovement2D";
constexpr std::size_t kMaxName = 0x7F;  // a header's length byte holds 7 bits

std::string stripNamespace(const std::string& name) {
    const std::size_t at = name.rfind("::");
    return at == std::string::npos ? name : name.substr(at + 2);
}

// The pose PDFs MRPT 2.5.8 can read into an action's pose change.
bool isPosePdfClass(const std::string& name) {
    static const char* const kPdfs[] = {"CPosePDFGaussian", "CPosePDFGaussianInf",
                                        "CPosePDFParticles", "CPosePDFSOG", "CPosePDFGrid"};
    const std::string bare = stripNamespace(name);
    return std::find(std::begin(kPdfs), std::end(kPdfs), bare) != std::end(kPdfs);
}

/// Where the object header holding `name` (found at `found` in `bytes`) starts: the length
/// byte before a class name that ends with `name` and is it alone or ends in "::" before it;
/// npos when the bytes there are no header.
std::size_t headerStart(const std::string& bytes, std::size_t found, const std::string& name) {
    const std::size_t name_end = found + name.size();
    for (std::size_t p = found; p > 0 && name_end - p <= kMaxName; --p)
        if (static_cast<unsigned char>(bytes[p - 1]) == (0x80 | (name_end - p)) &&
            stripNamespace(bytes.substr(p, name_end - p)) == name)
            return p - 1;
    return std::string::npos;
}

/// The little-endian uint32 at `at` (MRPT writes its counts and enums so on x86).
std::uint32_t uint32At(const std::string& bytes, std::size_t at) {
    std::uint32_t v = 0;
    for (int k = 3; k >= 0; --k)
        v = (v << 8) | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(k)]);
    return v;
}

}  // namespace

void MrptObjectGuard::refuse(const std::string& what) {
    const IoError error =
        IoError::at(in_.path(), 0, "record " + std::to_string(record_) + ": " + what);
    refusal_ = error.what();
    throw error;
}

// A container's header inside another record (a sensory frame among the actions of a
// collection, or within an observation) reads as an element MRPT then uses as the wrong class.
void MrptObjectGuard::checkContainers() {
    if (top_.empty() && !tail_.empty() && erased_ == 0) {
        const auto marker = static_cast<unsigned char>(tail_[0]);
        const std::size_t length = marker & 0x7F;
        if ((marker & 0x80) && tail_.size() >= 1 + length)
            top_ = stripNamespace(tail_.substr(1, length));
    }
    if (top_ == "CRawlog") return;  // the legacy layout: every record inside one container
    for (const std::string container : {"CSensoryFrame", "CActionCollection"}) {
        for (std::size_t found = tail_.find(container); found != std::string::npos;
             found = tail_.find(container, found + 1)) {
            const std::size_t name_end = found + container.size();
            const std::size_t start = headerStart(tail_, found, container);
            if (start == std::string::npos) continue;
            if (erased_ + start > 0)  // not the record's own header
                refuse("corrupt: a " + container + " inside " +
                       (top_.empty() ? std::string("another object") : "a " + top_));
            checkFirstElement(container, name_end);
        }
    }
}

// The record's own container header, ending at `name_end`: after its version byte and element
// count (uint32), the first element must be of the container's kind (later elements of another
// kind become empty pointers, which RawlogSource skips). CSensoryFrame versions 0
// and 1 keep an ID (and version 0 a time) before the count. Bytes not read yet are looked at on
// a later read.
void MrptObjectGuard::checkFirstElement(const std::string& container, std::size_t name_end) {
    if (name_end >= tail_.size()) return;
    const auto version = static_cast<unsigned char>(tail_[name_end]);
    const std::size_t before_count = container == "CSensoryFrame" ? (version == 0   ? 12
                                                                     : version == 1 ? 4
                                                                                    : 0)
                                                                  : 0;
    const std::size_t count_at = name_end + 1 + before_count, element_at = count_at + 4;
    if (element_at >= tail_.size()) return;
    const std::uint32_t count = uint32At(tail_, count_at);
    if (count == 0) return;
    // Each element takes at least 3 bytes (length, name, version): MRPT sizes its
    // element list at the count before reading one.
    if (count > can_hold_ / 3)
        refuse("corrupt: a " + container + " of " + std::to_string(count) +
               " elements, more than the file could hold");
    // Version 0 (MRPT before 0.5) sets the frame's time into every element it read, null or
    // not; only the first can be checked here (an element's length is known only by reading it).
    if (container == "CSensoryFrame" && version == 0 && count > 1)
        refuse("a CSensoryFrame of serialization version 0 holding " + std::to_string(count) +
               " observations: MRPT 2.5.8 reads them unchecked, so only frames of one are read "
               "in that version");
    const auto element_marker = static_cast<unsigned char>(tail_[element_at]);
    const std::size_t length = element_marker & 0x7F;
    if (!(element_marker & 0x80))
        refuse("corrupt: a " + container + " element that is not an object");
    if (element_at + 1 + length > tail_.size()) return;
    const std::string element = stripNamespace(tail_.substr(element_at + 1, length));
    const bool fits = container == "CSensoryFrame" ? element.rfind("CObservation", 0) == 0
                                                   : element.rfind("CActionRobotMovement", 0) == 0;
    if (!fits) refuse("corrupt: a " + element + " as the first element of a " + container);
}

size_t MrptObjectGuard::Read(void* buffer, size_t count) {
    const size_t n = in_.Read(buffer, count);
    followObjects(static_cast<const char*>(buffer), n);
    inspect(static_cast<const char*>(buffer), n);
    return n;
}

// MRPT reads an object's header as three reads: 1 byte (0x80 | the name's length), the name, the
// version byte (none for "nullptr"); after the object's fields, 1 byte, the end flag 0x88. Data
// read in one byte with the high bit set, followed by a read of exactly that many bytes that
// spell a class name, is not a case MRPT's classes have. An element of an action collection
// that is not an action, or a null object there, is read by MRPT and then copied through the
// empty pointer its cast gave: refused when its header is read.
void MrptObjectGuard::followObjects(const char* data, std::size_t n) {
    const auto isName = [](const char* p, std::size_t len) {
        if (len == 0 || !(std::isalpha(static_cast<unsigned char>(p[0])) || p[0] == '_'))
            return false;
        return std::all_of(p, p + len, [](char c) {
            return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':';
        });
    };
    const bool header = name_length_ > 0 && n == name_length_ && isName(data, n);
    if (maybe_end_ && !header && !open_.empty()) open_.pop_back();  // that 0x88 was an end flag
    maybe_end_ = false;
    name_length_ = 0;
    if (header) {
        const std::string name = stripNamespace(std::string(data, n));
        if (!open_.empty() && open_.back() == "CActionCollection" && name.rfind("CAction", 0) != 0)
            refuse("corrupt: " + (name == "nullptr" ? std::string("a null object") : "a " + name) +
                   " as an element of a CActionCollection, which holds actions only");
        // MRPT's objects nest a few deep; a corrupt record's false headers stop being followed.
        if (open_.size() < 64) open_.push_back(name);
        return;
    }
    if (n != 1) return;
    const auto b = static_cast<unsigned char>(data[0]);
    if (b == 0x88) maybe_end_ = true;  // an end flag, unless an 8-character name follows
    if ((b & 0x80) && (b & 0x7F) > 0) name_length_ = b & 0x7F;
}

size_t MrptObjectGuard::Write(const void*, size_t) {
    throw IoError::at(in_.path(), 0, "stream is read-only");
}

uint64_t MrptObjectGuard::Seek(int64_t offset, TSeekOrigin origin) {
    tail_.clear();
    return in_.Seek(offset, origin);
}

// CActionRobotMovement2D (every version MRPT reads, 0 to 7) keeps its pose change as a pose PDF
// read as an object: in versions 0 and 1 first, in 2 to 7 after the estimation method (int32)
// when that is not odometry (0). MRPT then copies it through a pointer it never checks, so any
// other object there, or none, crashes it. The check: the object header at that place must
// name a pose PDF.
void MrptObjectGuard::inspect(const char* data, std::size_t n) {
    tail_.append(data, n);
    checkContainers();
    // Without a header in progress, fewer bytes than a whole one are kept (so none is looked at
    // twice): the longest name, its length byte and the version.
    std::size_t keep_from = tail_.size() > kMaxName + 2 ? tail_.size() - kMaxName - 2 : 0;
    std::size_t done = 0;  // bytes before this are decided
    for (std::size_t found = tail_.find(kAction); found != std::string::npos;
         found = tail_.find(kAction, found + 1)) {
        const std::size_t name_end = found + kAction.size();
        const std::size_t start = headerStart(tail_, found, kAction);
        if (start == std::string::npos || start < done) continue;  // not an object header
        auto pending = [&] { keep_from = std::min(keep_from, start); };
        const std::size_t version_at = name_end;
        if (version_at >= tail_.size()) {
            pending();
            break;
        }
        const auto version = static_cast<std::uint8_t>(tail_[version_at]);
        std::size_t pdf_at = version_at + 1;
        if (version >= 2) {
            if (pdf_at + 4 > tail_.size()) {
                pending();
                break;
            }
            if (uint32At(tail_, pdf_at) == 0) {  // odometry: MRPT rebuilds the PDF itself
                done = pdf_at;
                continue;
            }
            pdf_at += 4;
        }
        if (pdf_at >= tail_.size()) {
            pending();
            break;
        }
        const auto marker = static_cast<unsigned char>(tail_[pdf_at]);
        const std::size_t name_length = marker & 0x7F;
        if ((marker & 0x80) && pdf_at + 1 + name_length > tail_.size()) {
            pending();
            break;
        }
        const std::string pdf = (marker & 0x80) ? tail_.substr(pdf_at + 1, name_length) : "";
        if (!isPosePdfClass(pdf))
            refuse("corrupt odometry action (" + tail_.substr(start + 1, name_end - start - 1) +
                   " version " + std::to_string(version) + "): its pose change is " +
                   (pdf.empty() ? std::string("not an object") : "a " + pdf) + ", not a pose PDF");
        done = pdf_at + 1 + name_length;
    }
    keep_from = std::max(keep_from, std::min(done, tail_.size()));
    tail_.erase(0, keep_from);
    erased_ += keep_from;
}

}  // namespace rbpf::io::detail
