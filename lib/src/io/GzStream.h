#pragma once

// zlib-backed MRPT streams: reading plain or gzip transparently with truncation detection,
// and writing plain or gzip with a real flush (mrpt::io::CFileGZOutputStream cannot flush).

#include <mrpt/io/CStream.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace rbpf::io::detail {

/// Reads a file, gzip or plain. Throws IoError naming the file on open failure, on a
/// truncated or corrupt gzip stream, and on read errors.
class GzInputStream : public mrpt::io::CStream {
   public:
    explicit GzInputStream(const std::string& path);
    ~GzInputStream() override;
    GzInputStream(const GzInputStream&) = delete;
    GzInputStream& operator=(const GzInputStream&) = delete;

    size_t Read(void* buffer, size_t count) override;
    size_t Write(const void* buffer, size_t count) override;
    uint64_t Seek(int64_t offset, TSeekOrigin origin = sFromBeginning) override;
    uint64_t getTotalBytesCount() const override { return file_size_; }
    uint64_t getPosition() const override;  ///< uncompressed offset
    std::string getStreamDescription() const override { return path_; }

    /// Up to `count` bytes; a truncated gzip tail just ends the data here (for sniffing).
    size_t readSome(void* buffer, size_t count);
    /// Fraction of the file (compressed bytes) consumed, in [0, 1].
    double progress() const;
    /// True at a clean end of data; throws IoError when the gzip stream ended early.
    bool atEnd();
    /// One text line without its '\n' (and '\r'); false at the end.
    bool readLine(std::string& line);
    void rewind();
    bool isGzip() const { return gzip_; }
    const std::string& path() const { return path_; }

   private:
    void checkError();
    std::string path_;
    void* file_ = nullptr;  // gzFile, kept opaque to keep zlib out of this header
    uint64_t file_size_ = 0;
    bool gzip_ = false;
};

/// Writes a file, gzip-compressed when `gzip`. flush() pushes everything to the OS.
class FileOutputStream : public mrpt::io::CStream {
   public:
    FileOutputStream(const std::string& path, bool gzip);
    ~FileOutputStream() override;
    FileOutputStream(const FileOutputStream&) = delete;
    FileOutputStream& operator=(const FileOutputStream&) = delete;

    size_t Read(void* buffer, size_t count) override;
    size_t Write(const void* buffer, size_t count) override;
    uint64_t Seek(int64_t offset, TSeekOrigin origin = sFromBeginning) override;
    uint64_t getTotalBytesCount() const override { return written_; }
    uint64_t getPosition() const override { return written_; }
    std::string getStreamDescription() const override { return path_; }

    void flush();
    void close();

   private:
    std::string path_;
    bool gzip_;
    void* gz_ = nullptr;
    std::FILE* plain_ = nullptr;
    uint64_t written_ = 0;
};

}  // namespace rbpf::io::detail
