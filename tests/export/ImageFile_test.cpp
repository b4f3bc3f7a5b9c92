// writePng and writePgm, checked against OpenCV: a PNG decodes (cv::imread) to exactly the pixels
// written, in OpenCV's B,G,R order, and is a well-formed PNG chunk by chunk; a PGM is byte for
// byte cv::imwrite's.
#include "TempDir.h"

#include <rbpf/core/Errors.h>
#include <rbpf/export/ImageFile.h>

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <string>
#include <vector>

using namespace rbpf::exporter;
using rbpf::test::TempDir;

namespace {

/// An 8-bit image in a buffer of rows `row_bytes` apart; the padding after each row's pixels is
/// filled with bytes that differ from its neighbours, so a writer that reads it shows.
struct Image {
    int width = 0, height = 0, channels = 1;
    std::size_t row_bytes = 0;
    std::vector<std::uint8_t> data;

    Image(int w, int h, int c, std::size_t padding = 0)
        : width(w),
          height(h),
          channels(c),
          row_bytes(static_cast<std::size_t>(w * c) + padding),
          data(row_bytes * static_cast<std::size_t>(h)) {
        for (std::size_t i = 0; i < data.size(); ++i)
            data[i] = static_cast<std::uint8_t>(0x5a + 77 * i);
    }
    std::uint8_t* row(int r) { return data.data() + static_cast<std::size_t>(r) * row_bytes; }
    /// The image as OpenCV sees it (no copy): the padding is outside the Mat.
    cv::Mat mat() {
        return cv::Mat(height, width, channels == 1 ? CV_8UC1 : CV_8UC3, data.data(), row_bytes);
    }
    void fillRandom(unsigned seed) {
        std::mt19937 rng(seed);
        std::uniform_int_distribution<int> byte(0, 255);
        for (int r = 0; r < height; ++r)
            for (int i = 0; i < width * channels; ++i)
                row(r)[i] = static_cast<std::uint8_t>(byte(rng));
    }
    /// Like a map: flat unknown (205), a free (254) block, a wall (0) line each way, and (in
    /// colour) a blue-ish diagonal.
    void fillMapLike() {
        mat().setTo(cv::Scalar::all(205));
        const cv::Mat m = mat();
        m(cv::Rect(width / 4, height / 4, width / 2, height / 2)).setTo(cv::Scalar::all(254));
        m.row(height / 2).setTo(cv::Scalar::all(0));
        m.col(width / 3).setTo(cv::Scalar::all(0));
        if (channels == 3)
            for (int k = 0; k < std::min(width, height); ++k) {
                std::uint8_t* p = row(k) + 3 * k;
                p[0] = 250;
                p[1] = 120;
                p[2] = 30;
            }
    }
};

void writePng(const std::string& path, Image& img) {
    rbpf::exporter::writePng(path, img.width, img.height, img.channels, img.data.data(),
                             img.row_bytes);
}

std::string readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Fails unless `path` decodes (cv::imread, unchanged) to exactly the pixels of `img`.
void expectDecodesTo(const std::string& path, Image& img) {
    const cv::Mat decoded = cv::imread(path, cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(decoded.empty()) << "cv::imread cannot read " << path;
    ASSERT_EQ(decoded.type(), img.channels == 1 ? CV_8UC1 : CV_8UC3);
    ASSERT_EQ(decoded.cols, img.width);
    ASSERT_EQ(decoded.rows, img.height);
    EXPECT_EQ(cv::norm(decoded, img.mat(), cv::NORM_INF), 0.0);
}

std::uint32_t u32(const std::string& s, std::size_t at) {
    return static_cast<std::uint32_t>(static_cast<std::uint8_t>(s[at])) << 24 |
           static_cast<std::uint32_t>(static_cast<std::uint8_t>(s[at + 1])) << 16 |
           static_cast<std::uint32_t>(static_cast<std::uint8_t>(s[at + 2])) << 8 |
           static_cast<std::uint32_t>(static_cast<std::uint8_t>(s[at + 3]));
}

struct Chunk {
    std::string type, data;
};

/// The chunks of a PNG file, each one's CRC checked; fails on a bad signature, CRC or length.
std::vector<Chunk> chunksOf(const std::string& file) {
    std::vector<Chunk> chunks;
    EXPECT_EQ(file.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    std::size_t at = 8;
    while (at + 12 <= file.size()) {
        const std::size_t size = u32(file, at);
        if (at + 12 + size > file.size()) break;
        Chunk c{file.substr(at + 4, 4), file.substr(at + 8, size)};
        const auto* typed = reinterpret_cast<const Bytef*>(file.data() + at + 4);
        EXPECT_EQ(crc32(0L, typed, static_cast<uInt>(4 + size)), u32(file, at + 8 + size))
            << "CRC of chunk " << chunks.size() << " (" << c.type << ")";
        chunks.push_back(c);
        at += 12 + size;
    }
    EXPECT_EQ(at, file.size()) << "bytes after the last whole chunk";
    return chunks;
}

/// The inflated zlib stream of the IDAT chunks (empty when it does not inflate).
std::string inflateAll(const std::string& compressed, std::size_t expected) {
    std::string out(expected + 1, '\0');  // one spare byte catches a stream that is too long
    uLongf size = static_cast<uLongf>(out.size());
    if (uncompress(reinterpret_cast<Bytef*>(out.data()), &size,
                   reinterpret_cast<const Bytef*>(compressed.data()),
                   static_cast<uLong>(compressed.size())) != Z_OK)
        return {};
    out.resize(size);
    return out;
}

}  // namespace

TEST(ImageFile, APngDecodesToThePixelsWritten) {
    TempDir dir;
    const int sizes[][2] = {{1, 1}, {7, 3}, {1000, 600}};
    for (const int channels : {1, 3})
        for (const auto& size : sizes)
            for (const bool random : {true, false}) {
                SCOPED_TRACE(std::to_string(size[0]) + "x" + std::to_string(size[1]) + "x" +
                             std::to_string(channels) + (random ? " random" : " map-like"));
                Image img(size[0], size[1], channels);
                if (random)
                    img.fillRandom(static_cast<unsigned>(size[0] + channels));
                else
                    img.fillMapLike();
                const std::string path = dir.file("image.png");
                writePng(path, img);
                expectDecodesTo(path, img);
            }
}

TEST(ImageFile, AFlatPngDecodesToThePixelsWritten) {
    TempDir dir;
    for (const int channels : {1, 3}) {
        Image img(1000, 600, channels);
        img.mat().setTo(cv::Scalar(254, 205, 0));
        const std::string path = dir.file("flat.png");
        writePng(path, img);
        expectDecodesTo(path, img);
        EXPECT_LT(std::filesystem::file_size(path), 10000u) << "a flat image compresses";
    }
}

TEST(ImageFile, APngSkipsTheRowPadding) {
    TempDir dir;
    // Padding of 1 and 5 bytes: rows that start off any alignment, and for colour rows whose
    // stride is not a multiple of 3.
    for (const int channels : {1, 3})
        for (const std::size_t padding : {1u, 5u}) {
            SCOPED_TRACE(std::to_string(channels) + " channels, padding " +
                         std::to_string(padding));
            Image random(57, 41, channels, padding), map(300, 200, channels, padding);
            random.fillRandom(9);
            map.fillMapLike();
            writePng(dir.file("random.png"), random);
            expectDecodesTo(dir.file("random.png"), random);
            writePng(dir.file("map.png"), map);
            expectDecodesTo(dir.file("map.png"), map);
        }
}

TEST(ImageFile, AColourPngIsRgbAndShowsOpenCvsColours) {
    TempDir dir;
    Image img(4, 2, 3);
    img.mat().setTo(cv::Scalar(10, 20, 30));  // B, G, R
    writePng(dir.file("ours.png"), img);
    ASSERT_TRUE(cv::imwrite(dir.file("opencv.png"), img.mat()));

    const cv::Mat ours = cv::imread(dir.file("ours.png"), cv::IMREAD_UNCHANGED);
    const cv::Mat theirs = cv::imread(dir.file("opencv.png"), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(ours.empty());
    ASSERT_EQ(ours.type(), CV_8UC3);
    ASSERT_EQ(ours.size(), cv::Size(4, 2));
    EXPECT_EQ(ours.at<cv::Vec3b>(1, 3), cv::Vec3b(10, 20, 30));
    EXPECT_EQ(cv::norm(ours, theirs, cv::NORM_INF), 0.0);

    // In the file itself: colour type 2 (RGB), and the first pixel's bytes R, G, B.
    const std::vector<Chunk> chunks = chunksOf(readBytes(dir.file("ours.png")));
    ASSERT_GE(chunks.size(), 3u);
    ASSERT_EQ(chunks[0].type, "IHDR");
    EXPECT_EQ(chunks[0].data[9], 2);
    const std::string raw = inflateAll(chunks[1].data, 2 * (1 + 4 * 3));
    ASSERT_EQ(raw.size(), 2u * (1 + 4 * 3));
    EXPECT_EQ(raw[0], 0) << "row 0 has no row above: no filter";
    EXPECT_EQ(raw.substr(1, 3), "\x1e\x14\x0a");
}

TEST(ImageFile, APngIsWellFormedChunkByChunk) {
    TempDir dir;
    for (const int channels : {1, 3}) {
        SCOPED_TRACE(std::to_string(channels) + " channels");
        Image img(1000, 600, channels);
        img.fillRandom(3);
        const std::string path = dir.file("image.png");
        writePng(path, img);
        const std::vector<Chunk> chunks = chunksOf(readBytes(path));
        ASSERT_GE(chunks.size(), 3u);

        // IHDR first: 1000 x 600, 8 bits, grey or RGB, deflate, filter method 0, no interlace.
        ASSERT_EQ(chunks.front().type, "IHDR");
        const std::string& ihdr = chunks.front().data;
        ASSERT_EQ(ihdr.size(), 13u);
        EXPECT_EQ(u32(ihdr, 0), 1000u);
        EXPECT_EQ(u32(ihdr, 4), 600u);
        EXPECT_EQ(ihdr.substr(8),
                  std::string(channels == 1 ? "\x08\x00" : "\x08\x02", 2) + std::string(3, '\0'));

        // Then only IDATs, more than one for 1.8 MB of noise, then an empty IEND.
        ASSERT_EQ(chunks.back().type, "IEND");
        EXPECT_TRUE(chunks.back().data.empty());
        std::string stream;
        for (std::size_t k = 1; k + 1 < chunks.size(); ++k) {
            EXPECT_EQ(chunks[k].type, "IDAT") << "chunk " << k;
            stream += chunks[k].data;
        }
        if (channels == 3) {
            EXPECT_GT(chunks.size(), 3u);
        }

        // The zlib stream holds 600 scanlines of a filter type (0-4) and 1000 pixels.
        const std::size_t line = 1 + 1000u * static_cast<std::size_t>(channels);
        const std::string raw = inflateAll(stream, 600 * line);
        ASSERT_EQ(raw.size(), 600 * line);
        for (std::size_t r = 0; r < 600; ++r)
            ASSERT_LE(static_cast<std::uint8_t>(raw[r * line]), 4) << "row " << r;
    }
}

TEST(ImageFile, AMapPngIsNoLargerThanOpenCvs) {
    TempDir dir;
    for (const int channels : {1, 3}) {
        Image img(1000, 600, channels);
        img.fillMapLike();
        writePng(dir.file("ours.png"), img);
        ASSERT_TRUE(cv::imwrite(dir.file("opencv.png"), img.mat()));
        EXPECT_LE(std::filesystem::file_size(dir.file("ours.png")),
                  std::filesystem::file_size(dir.file("opencv.png")));
    }
}

TEST(ImageFile, AnExistingFileIsReplaced) {
    TempDir dir;
    const std::string path = dir.file("image.png");
    Image big(500, 400, 3), small(3, 2, 1);
    big.fillRandom(1);
    small.fillRandom(2);
    writePng(path, big);
    writePng(path, small);
    expectDecodesTo(path, small);
    writePgm(path, small.width, small.height, small.data.data(), small.row_bytes);
    ASSERT_TRUE(cv::imwrite(dir.file("opencv.pgm"), small.mat()));
    EXPECT_EQ(readBytes(path), readBytes(dir.file("opencv.pgm")));
}

TEST(ImageFile, APgmIsByteIdenticalToOpenCvs) {
    TempDir dir;
    struct Case {
        int width, height;
        std::size_t padding;
        bool random;
    };
    for (const Case& c :
         {Case{1, 1, 0, true}, Case{7, 3, 0, true}, Case{7, 3, 3, true}, Case{1000, 600, 0, true},
          Case{1000, 600, 0, false}, Case{1600, 1700, 13, false}}) {
        SCOPED_TRACE(std::to_string(c.width) + "x" + std::to_string(c.height) + " padding " +
                     std::to_string(c.padding));
        Image img(c.width, c.height, 1, c.padding);
        if (c.random)
            img.fillRandom(static_cast<unsigned>(c.width));
        else
            img.fillMapLike();
        writePgm(dir.file("ours.pgm"), img.width, img.height, img.data.data(), img.row_bytes);
        ASSERT_TRUE(cv::imwrite(dir.file("opencv.pgm"), img.mat()));
        const std::string ours = readBytes(dir.file("ours.pgm"));
        EXPECT_EQ(ours.substr(0, 3), "P5\n");
        EXPECT_TRUE(ours == readBytes(dir.file("opencv.pgm")));  // no 1 MB diff on failure
    }
}

TEST(ImageFile, AnUnwritablePathIsAnIoErrorNamingIt) {
    TempDir dir;
    Image img(7, 3, 1);
    const std::string path = dir.file("missing/map.png");
    const auto expectIoError = [&](const std::string& p, bool png) {
        SCOPED_TRACE(p);
        try {
            if (png)
                writePng(p, img);
            else
                writePgm(p, img.width, img.height, img.data.data(), img.row_bytes);
            ADD_FAILURE() << "no IoError";
        } catch (const rbpf::IoError& e) {
            EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
        }
    };
    expectIoError(path, true);
    expectIoError(dir.file("missing/map.pgm"), false);
    expectIoError(dir.path(), true);  // a folder
    // A device that is always full: opening works, every write fails.
    if (std::filesystem::exists("/dev/full")) {
        expectIoError("/dev/full", true);
        expectIoError("/dev/full", false);
    }
}

TEST(ImageFile, BadArgumentsAreRuntimeErrorsAndWriteNothing) {
    TempDir dir;
    const std::string path = dir.file("bad.png");
    const std::vector<std::uint8_t> pixels(64, 128);
    const std::uint8_t* p = pixels.data();
    EXPECT_THROW(writePng(path, 0, 3, 1, p, 4), rbpf::RuntimeError);
    EXPECT_THROW(writePng(path, 4, 0, 1, p, 4), rbpf::RuntimeError);
    EXPECT_THROW(writePng(path, -4, 3, 1, p, 4), rbpf::RuntimeError);
    EXPECT_THROW(writePng(path, 4, -3, 1, p, 4), rbpf::RuntimeError);
    for (const int channels : {0, 2, 4, -1})
        EXPECT_THROW(writePng(path, 4, 3, channels, p, 16), rbpf::RuntimeError) << channels;
    EXPECT_THROW(writePng(path, 4, 3, 1, nullptr, 4), rbpf::RuntimeError);
    EXPECT_THROW(writePng(path, 4, 3, 1, p, 3), rbpf::RuntimeError);
    EXPECT_THROW(writePng(path, 4, 3, 3, p, 11), rbpf::RuntimeError);
    EXPECT_THROW(writePgm(path, 0, 3, p, 4), rbpf::RuntimeError);
    EXPECT_THROW(writePgm(path, 4, 0, p, 4), rbpf::RuntimeError);
    EXPECT_THROW(writePgm(path, 4, 3, nullptr, 4), rbpf::RuntimeError);
    EXPECT_THROW(writePgm(path, 4, 3, p, 3), rbpf::RuntimeError);
    EXPECT_FALSE(std::filesystem::exists(path));
    // ... and the smallest good arguments work.
    EXPECT_NO_THROW(writePng(path, 4, 3, 3, p, 12));
    EXPECT_NO_THROW(writePgm(dir.file("ok.pgm"), 4, 3, p, 4));
}
