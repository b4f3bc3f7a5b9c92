#include <rbpf/core/Errors.h>
#include <rbpf/export/ImageFile.h>

#ifndef ZLIB_CONST
#define ZLIB_CONST  // z_stream::next_in is const
#endif
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <vector>

namespace rbpf::exporter {

namespace {

/// The file at `path`, created or truncated, every write checked: a failure to open, write or
/// close it is an IoError naming the path.
class OutputFile {
   public:
    explicit OutputFile(const std::string& path)
        : path_(path), file_(std::fopen(path.c_str(), "wb")) {
        if (!file_) fail();
    }

    void write(const void* data, std::size_t size) {
        if (size != 0 && std::fwrite(data, 1, size, file_.get()) != size) fail();
    }

    /// Flushes and closes the file; a write the buffer held back fails here.
    void close() {
        const bool bad = std::ferror(file_.get()) != 0;
        if (std::fclose(file_.release()) != 0 || bad) fail();
    }

   private:
    struct Closer {
        void operator()(std::FILE* f) const { std::fclose(f); }
    };

    [[noreturn]] void fail() const {
        throw IoError::at(path_, 0, std::string("cannot write file: ") + std::strerror(errno));
    }

    std::string path_;
    std::unique_ptr<std::FILE, Closer> file_;
};

void checkImage(const char* what, int width, int height, int channels, const std::uint8_t* pixels,
                std::size_t row_bytes) {
    if (width <= 0 || height <= 0)
        throw RuntimeError(std::string(what) + ": image size " + std::to_string(width) + "x" +
                           std::to_string(height) + " is not positive");
    if (!pixels) throw RuntimeError(std::string(what) + ": no pixels");
    if (row_bytes < static_cast<std::size_t>(width) * static_cast<std::size_t>(channels))
        throw RuntimeError(std::string(what) + ": row_bytes " + std::to_string(row_bytes) +
                           " is less than width * channels = " +
                           std::to_string(static_cast<long long>(width) * channels));
}

void putU32(std::uint8_t* at, std::uint32_t v) {
    at[0] = static_cast<std::uint8_t>(v >> 24);
    at[1] = static_cast<std::uint8_t>(v >> 16);
    at[2] = static_cast<std::uint8_t>(v >> 8);
    at[3] = static_cast<std::uint8_t>(v);
}

/// One PNG chunk: length, type, data, and the CRC-32 of type and data.
void writeChunk(OutputFile& out, const char (&type)[5], const std::uint8_t* data,
                std::size_t size) {
    std::uint8_t head[8];
    putU32(head, static_cast<std::uint32_t>(size));
    std::memcpy(head + 4, type, 4);
    uLong crc = crc32(0L, head + 4, 4);
    if (size != 0) crc = crc32_z(crc, data, size);
    std::uint8_t tail[4];
    putU32(tail, static_cast<std::uint32_t>(crc));
    out.write(head, sizeof head);
    out.write(data, size);
    out.write(tail, sizeof tail);
}

/// Deflates what it is given into the zlib stream of the image, written as IDAT chunks of up to
/// kChunkBytes as the compressed data comes out.
class IdatStream {
   public:
    static constexpr std::size_t kChunkBytes = 64 * 1024;

    explicit IdatStream(OutputFile& out) : out_(out), buffer_(kChunkBytes) {
        // Level 1 with Z_RLE (matches at distance 1 only) is cv::imwrite's default: fast, and
        // on Up-filtered map rows (long runs of 0) about as small as the slower levels.
        if (deflateInit2(&z_, Z_BEST_SPEED, Z_DEFLATED, 15, 8, Z_RLE) != Z_OK)
            throw RuntimeError("png: cannot start zlib's deflate");
        z_.next_out = buffer_.data();
        z_.avail_out = static_cast<uInt>(buffer_.size());
    }
    ~IdatStream() { deflateEnd(&z_); }
    IdatStream(const IdatStream&) = delete;
    IdatStream& operator=(const IdatStream&) = delete;

    void add(const std::uint8_t* data, std::size_t size) {
        while (size > 0) {
            const std::size_t piece = std::min<std::size_t>(size, std::numeric_limits<uInt>::max());
            z_.next_in = data;
            z_.avail_in = static_cast<uInt>(piece);
            while (z_.avail_in > 0) step(Z_NO_FLUSH);
            data += piece;
            size -= piece;
        }
    }

    /// Ends the zlib stream and writes what is left of it.
    void finish() {
        while (step(Z_FINISH) != Z_STREAM_END) {
        }
        if (z_.avail_out < buffer_.size()) emit();
    }

   private:
    int step(int flush) {
        if (z_.avail_out == 0) emit();
        const int rc = deflate(&z_, flush);
        if (rc != Z_OK && rc != Z_STREAM_END) throw RuntimeError("png: zlib's deflate failed");
        return rc;
    }

    void emit() {
        writeChunk(out_, "IDAT", buffer_.data(), buffer_.size() - z_.avail_out);
        z_.next_out = buffer_.data();
        z_.avail_out = static_cast<uInt>(buffer_.size());
    }

    OutputFile& out_;
    std::vector<std::uint8_t> buffer_;
    z_stream z_{};
};

constexpr std::uint8_t kFilterNone = 0, kFilterUp = 2;

/// Row `row` of the image as PNG scanline bytes: its filter type, then the row (B,G,R turned to
/// R,G,B) Up-filtered against row - 1, or unfiltered for row 0 (whose row above is all zeros).
/// Up works channel by channel, so filtering the BGR bytes and swapping is the same as swapping
/// and filtering.
void filterRow(const std::uint8_t* pixels, std::size_t row_bytes, std::size_t row, int width,
               int channels, std::uint8_t* line) {
    const std::uint8_t* cur = pixels + row * row_bytes;
    const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(channels);
    std::uint8_t* out = line + 1;
    if (row == 0) {
        line[0] = kFilterNone;
        if (channels == 1) {
            std::memcpy(out, cur, n);
        } else {
            for (std::size_t i = 0; i < n; i += 3) {
                out[i] = cur[i + 2];
                out[i + 1] = cur[i + 1];
                out[i + 2] = cur[i];
            }
        }
        return;
    }
    const std::uint8_t* prev = cur - row_bytes;
    line[0] = kFilterUp;
    if (channels == 1) {
        for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<std::uint8_t>(cur[i] - prev[i]);
    } else {
        for (std::size_t i = 0; i < n; i += 3) {
            out[i] = static_cast<std::uint8_t>(cur[i + 2] - prev[i + 2]);
            out[i + 1] = static_cast<std::uint8_t>(cur[i + 1] - prev[i + 1]);
            out[i + 2] = static_cast<std::uint8_t>(cur[i] - prev[i]);
        }
    }
}

}  // namespace

void writePng(const std::string& path, int width, int height, int channels,
              const std::uint8_t* pixels, std::size_t row_bytes) {
    if (channels != 1 && channels != 3)
        throw RuntimeError("png: " + std::to_string(channels) +
                           " channels (need 1, grey, or 3, B,G,R)");
    checkImage("png", width, height, channels, pixels, row_bytes);

    OutputFile out(path);
    static const std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    out.write(kSignature, sizeof kSignature);

    std::uint8_t ihdr[13];
    putU32(ihdr, static_cast<std::uint32_t>(width));
    putU32(ihdr + 4, static_cast<std::uint32_t>(height));
    // 8 bits per sample; colour type grey (0) or RGB (2); deflate, adaptive filtering, no
    // interlace.
    ihdr[8] = 8;
    ihdr[9] = static_cast<std::uint8_t>(channels == 1 ? 0 : 2);
    ihdr[10] = ihdr[11] = ihdr[12] = 0;
    writeChunk(out, "IHDR", ihdr, sizeof ihdr);

    std::vector<std::uint8_t> line(1 + static_cast<std::size_t>(width) *
                                           static_cast<std::size_t>(channels));
    IdatStream idat(out);
    for (std::size_t row = 0; row < static_cast<std::size_t>(height); ++row) {
        filterRow(pixels, row_bytes, row, width, channels, line.data());
        idat.add(line.data(), line.size());
    }
    idat.finish();

    writeChunk(out, "IEND", nullptr, 0);
    out.close();
}

void writePgm(const std::string& path, int width, int height, const std::uint8_t* pixels,
              std::size_t row_bytes) {
    checkImage("pgm", width, height, 1, pixels, row_bytes);
    OutputFile out(path);
    // cv::imwrite's header (OpenCV 4.6, grfmt_pxm.cpp): no comment line.
    char header[64];
    const int size = std::snprintf(header, sizeof header, "P5\n%d %d\n255\n", width, height);
    out.write(header, static_cast<std::size_t>(size));
    const std::size_t w = static_cast<std::size_t>(width);
    if (row_bytes == w) {
        out.write(pixels, w * static_cast<std::size_t>(height));
    } else {
        for (std::size_t row = 0; row < static_cast<std::size_t>(height); ++row)
            out.write(pixels + row * row_bytes, w);
    }
    out.close();
}

}  // namespace rbpf::exporter
