#include <rbpf/core/Errors.h>
#include <rbpf/export/MrptMapFiles.h>
#include <rbpf/io/MrptObjectBytes.h>

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>

namespace rbpf::exporter {

namespace {

// A gzip file written in pieces; IoError naming the file when a piece cannot be written. A file
// not closed (an error part-way) is removed.
class GzFile {
   public:
    explicit GzFile(std::string path) : path_(std::move(path)) {
        errno = 0;
        gz_ = gzopen(path_.c_str(), "wb1");  // fast: the cells and scans compress well at any level
        if (!gz_)
            throw IoError(path_ + ": cannot write file: " +
                          (errno ? std::strerror(errno) : "zlib cannot open it"));
    }
    ~GzFile() {
        if (!gz_) return;
        gzclose(gz_);
        std::remove(path_.c_str());
    }
    GzFile(const GzFile&) = delete;
    GzFile& operator=(const GzFile&) = delete;

    void write(const io::ObjectBytes& bytes) {
        std::size_t at = 0;
        while (at < bytes.size()) {
            const auto n =
                static_cast<unsigned>(std::min<std::size_t>(bytes.size() - at, 1u << 30));
            if (gzwrite(gz_, bytes.data() + at, n) != static_cast<int>(n)) fail(zlibError());
            at += n;
        }
    }
    void close() {
        const int status = gzclose(gz_);
        gz_ = nullptr;
        if (status != Z_OK) {
            std::remove(path_.c_str());
            throw IoError(path_ + ": cannot write file: " +
                          (status == Z_ERRNO ? std::strerror(errno) : "closing it failed"));
        }
    }

   private:
    std::string zlibError() const {
        int code = 0;
        const char* message = gzerror(gz_, &code);
        if (code == Z_ERRNO) return std::strerror(errno);
        return message && *message ? message : "unknown zlib error";
    }
    [[noreturn]] void fail(const std::string& why) {
        throw IoError(path_ + ": cannot write file: " + why);  // the destructor removes it
    }

    std::string path_;
    gzFile gz_ = nullptr;
};

// Whether `bytes` is one whole CObservation2DRangeScan as CArchive writes it: its header, at
// least the version byte, the end marker.
bool isScanObject(const io::ObjectBytes& bytes) {
    static const std::string kName = "mrpt::obs::CObservation2DRangeScan";
    const std::size_t header = 1 + kName.size();
    return bytes.size() > header + 1 && bytes[0] == (0x80 | kName.size()) &&
           std::equal(kName.begin(), kName.end(), bytes.begin() + 1) &&
           bytes.back() == io::MrptArchiveWriter::kEndOfObject;
}

}  // namespace

void writeGridmap(const map::GridCells& grid, const std::string& path) {
    const io::ObjectBytes bytes = io::gridObjectBytes(grid);
    GzFile out(path);
    out.write(bytes);
    out.close();
}

void writeSimplemap(const std::vector<TimedPose>& path,
                    const std::vector<std::shared_ptr<const io::ObjectBytes>>& scans,
                    const std::string& file) {
    if (path.size() != scans.size())
        throw RuntimeError(file + ": " + std::to_string(path.size()) + " poses for " +
                           std::to_string(scans.size()) + " scans");
    std::uint32_t pairs = 0;
    for (std::size_t i = 0; i < scans.size(); ++i) {
        if (!scans[i]) continue;
        if (!isScanObject(*scans[i]))
            throw RuntimeError(file + ": scan " + std::to_string(i) +
                               " is not a serialized CObservation2DRangeScan");
        ++pairs;
    }

    // CSimpleMap (version 1): the number of pairs, then each pair's pose PDF and sensory frame,
    // whole objects. The scans go to the file as they are, between the bytes around them.
    GzFile out(file);
    io::ObjectBytes bytes;
    io::MrptArchiveWriter archive(bytes);
    archive.beginObject("mrpt::maps::CSimpleMap", 1);
    archive.u32(pairs);
    for (std::size_t i = 0; i < path.size(); ++i) {
        if (!scans[i]) continue;
        const Pose2& p = path[i].pose;
        archive.beginObject("mrpt::poses::CPose3DPDFGaussian", 1);
        io::writePose3D(archive, p.x, p.y, p.theta);
        // The 6 x 6 covariance, zero, as its upper triangle: 6 diagonal + 15 off-diagonal.
        for (int k = 0; k < 21; ++k) archive.f64(0.0);
        archive.endObject();
        archive.beginObject("mrpt::obs::CSensoryFrame", 2);
        archive.u32(1);  // observations
        out.write(bytes);
        bytes.clear();
        out.write(*scans[i]);
        archive.endObject();  // the frame's
    }
    archive.endObject();  // the map's
    out.write(bytes);
    out.close();
}

}  // namespace rbpf::exporter
