#include "GzStream.h"

#include <rbpf/core/Errors.h>

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

namespace rbpf::io::detail {

namespace {
gzFile gz(void* f) { return static_cast<gzFile>(f); }
}  // namespace

GzInputStream::GzInputStream(const std::string& path) : path_(path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw IoError::at(path, 0, "no such file");
    if (std::filesystem::is_directory(path, ec)) throw IoError::at(path, 0, "is a directory");
    file_size_ = std::filesystem::file_size(path, ec);
    if (ec) throw IoError::at(path, 0, "cannot read: " + ec.message());
    if (file_size_ == 0) throw IoError::at(path, 0, "empty file");
    if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
        unsigned char magic[2] = {0, 0};
        gzip_ = std::fread(magic, 1, 2, f) == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
        std::fclose(f);
    } else {
        throw IoError::at(path, 0, std::string("cannot open: ") + std::strerror(errno));
    }
    file_ = gzopen(path.c_str(), "rb");
    if (!file_) throw IoError::at(path, 0, std::string("cannot open: ") + std::strerror(errno));
    gzbuffer(gz(file_), 1 << 16);
}

GzInputStream::~GzInputStream() {
    if (file_) gzclose(gz(file_));
}

void GzInputStream::checkError() {
    int code = Z_OK;
    const char* msg = gzerror(gz(file_), &code);
    if (code == Z_OK) return;
    if (code == Z_BUF_ERROR)
        throw IoError::at(path_, 0, "truncated gzip data (unexpected end of file)");
    throw IoError::at(path_, 0, std::string("corrupt or unreadable data: ") + (msg ? msg : "?"));
}

size_t GzInputStream::Read(void* buffer, size_t count) {
    size_t total = 0;
    auto* out = static_cast<char*>(buffer);
    while (total < count) {
        const unsigned chunk = static_cast<unsigned>(std::min<size_t>(count - total, 1u << 30));
        const int n = gzread(gz(file_), out + total, chunk);
        if (n < 0) checkError();
        if (n <= 0) break;
        total += static_cast<size_t>(n);
    }
    if (total < count) checkError();
    return total;
}

size_t GzInputStream::readSome(void* buffer, size_t count) {
    const int n =
        gzread(gz(file_), buffer, static_cast<unsigned>(std::min<size_t>(count, 1u << 30)));
    return n > 0 ? static_cast<size_t>(n) : 0;
}

size_t GzInputStream::Write(const void*, size_t) {
    throw IoError::at(path_, 0, "stream is read-only");
}

uint64_t GzInputStream::Seek(int64_t offset, TSeekOrigin origin) {
    if (origin != sFromBeginning) throw IoError::at(path_, 0, "unsupported seek");
    const auto r = gzseek(gz(file_), static_cast<z_off_t>(offset), SEEK_SET);
    if (r < 0) checkError();
    return static_cast<uint64_t>(r < 0 ? 0 : r);
}

uint64_t GzInputStream::getPosition() const {
    const auto p = gztell(gz(file_));
    return p < 0 ? 0 : static_cast<uint64_t>(p);
}

double GzInputStream::progress() const {
    const auto p = gzip_ ? gzoffset(gz(file_)) : gztell(gz(file_));
    if (p <= 0 || file_size_ == 0) return 0.0;
    return std::min(1.0, static_cast<double>(p) / static_cast<double>(file_size_));
}

bool GzInputStream::atEnd() {
    const int c = gzgetc(gz(file_));
    if (c < 0) {
        checkError();
        return true;
    }
    gzungetc(c, gz(file_));
    return false;
}

bool GzInputStream::readLine(std::string& line) {
    line.clear();
    char buf[8192];
    bool any = false;
    while (gzgets(gz(file_), buf, sizeof(buf))) {
        any = true;
        const size_t n = std::strlen(buf);
        if (n > 0 && buf[n - 1] == '\n') {
            line.append(buf, n - 1);
            if (!line.empty() && line.back() == '\r') line.pop_back();
            return true;
        }
        line.append(buf, n);
    }
    checkError();
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return any;
}

void GzInputStream::rewind() {
    if (gzrewind(gz(file_)) != 0) checkError();
}

FileOutputStream::FileOutputStream(const std::string& path, bool gzip) : path_(path), gzip_(gzip) {
    if (gzip_) {
        gz_ = gzopen(path.c_str(), "wb6");
        if (!gz_) throw IoError::at(path, 0, std::string("cannot create: ") + std::strerror(errno));
    } else {
        plain_ = std::fopen(path.c_str(), "wb");
        if (!plain_)
            throw IoError::at(path, 0, std::string("cannot create: ") + std::strerror(errno));
    }
}

FileOutputStream::~FileOutputStream() {
    try {
        close();
    } catch (...) {
    }
}

size_t FileOutputStream::Read(void*, size_t) {
    throw IoError::at(path_, 0, "stream is write-only");
}

size_t FileOutputStream::Write(const void* buffer, size_t count) {
    if (count == 0) return 0;
    size_t done = 0;
    if (gz_) {
        const int n = gzwrite(gz(gz_), buffer, static_cast<unsigned>(count));
        done = n > 0 ? static_cast<size_t>(n) : 0;
    } else if (plain_) {
        done = std::fwrite(buffer, 1, count, plain_);
    }
    if (done != count) throw IoError::at(path_, 0, "write failed (disk full or file closed?)");
    written_ += done;
    return done;
}

uint64_t FileOutputStream::Seek(int64_t, TSeekOrigin) {
    throw IoError::at(path_, 0, "unsupported seek on an output log");
}

void FileOutputStream::flush() {
    const bool ok =
        gz_ ? gzflush(gz(gz_), Z_SYNC_FLUSH) == Z_OK : (plain_ ? std::fflush(plain_) == 0 : true);
    if (!ok) throw IoError::at(path_, 0, "flush failed");
}

void FileOutputStream::close() {
    bool ok = true;
    if (gz_) ok = gzclose(gz(gz_)) == Z_OK;
    if (plain_) ok = std::fclose(plain_) == 0;
    gz_ = nullptr;
    plain_ = nullptr;
    if (!ok) throw IoError::at(path_, 0, "closing failed");
}

}  // namespace rbpf::io::detail
