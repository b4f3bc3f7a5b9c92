// Streaming parser: garbage, split packets, bad checksums, impossible lengths, random bytes.
#include <rbpf/live/KobukiPacketParser.h>
#include <rbpf/live/KobukiProtocol.h>

#include <gtest/gtest.h>

#include <random>

using namespace rbpf::live::kobuki;

namespace {

// Distinct valid frames: Base Control with speed = i.
Bytes testFrame(int i) { return frame(encodeBaseControl({std::int16_t(i), 0})); }

struct Collector {
    std::vector<Bytes> payloads;
    PacketParser::PayloadHandler handler() {
        return [this](const std::uint8_t* p, std::size_t n) { payloads.emplace_back(p, p + n); };
    }
    std::vector<int> speeds() const {
        std::vector<int> out;
        for (const auto& p : payloads) {
            Commands c;
            if (decodeCommands(p.data(), p.size(), c) && c.base_control)
                out.push_back(c.base_control->speed_mm_s);
        }
        return out;
    }
};

void append(Bytes& a, const Bytes& b) { a.insert(a.end(), b.begin(), b.end()); }

}  // namespace

TEST(KobukiPacketParser, GarbageBetweenFramesIsDiscarded) {
    Bytes stream{0x00, 0x55, 0xAA, 0x13, 0xFF};
    append(stream, testFrame(1));
    append(stream, Bytes{0xAA, 0xAA, 0x01});
    append(stream, testFrame(2));
    append(stream, testFrame(3));
    PacketParser parser;
    Collector c;
    parser.feed(stream.data(), stream.size(), c.handler());
    EXPECT_EQ(c.speeds(), (std::vector<int>{1, 2, 3}));
    EXPECT_EQ(parser.stats().packets, 3u);
    EXPECT_EQ(parser.stats().discarded_bytes, 8u);
    EXPECT_EQ(parser.stats().bad_checksums, 0u);
    EXPECT_EQ(parser.buffered(), 0u);
}

TEST(KobukiPacketParser, FramesSplitAtEveryByteBoundary) {
    Bytes stream;
    for (int i = 0; i < 4; ++i) append(stream, testFrame(10 + i));
    for (std::size_t cut = 0; cut <= stream.size(); ++cut) {
        PacketParser parser;
        Collector c;
        parser.feed(stream.data(), cut, c.handler());
        parser.feed(stream.data() + cut, stream.size() - cut, c.handler());
        ASSERT_EQ(c.speeds(), (std::vector<int>{10, 11, 12, 13})) << "cut at " << cut;
        EXPECT_EQ(parser.stats().discarded_bytes, 0u);
    }
    // One byte at a time.
    PacketParser parser;
    Collector c;
    for (auto b : stream) parser.feed(&b, 1, c.handler());
    EXPECT_EQ(c.payloads.size(), 4u);
}

TEST(KobukiPacketParser, BadChecksumIsCountedAndTheNextFrameFound) {
    Bytes bad = testFrame(5);
    bad.back() ^= 0x01;
    Bytes stream = testFrame(4);
    append(stream, bad);
    append(stream, testFrame(6));
    PacketParser parser;
    Collector c;
    parser.feed(stream.data(), stream.size(), c.handler());
    EXPECT_EQ(c.speeds(), (std::vector<int>{4, 6}));
    EXPECT_EQ(parser.stats().bad_checksums, 1u);
    EXPECT_EQ(parser.stats().packets, 2u);
}

TEST(KobukiPacketParser, TruncatedFrameDoesNotSwallowTheNextOne) {
    // A header claiming 200 bytes, cut short by real frames: once the claimed length has
    // arrived and failed its checksum, the hunt restarts inside it and finds the real ones.
    Bytes stream{0xAA, 0x55, 200, 0x01, 0x02};
    for (int i = 0; i < 25; ++i) append(stream, testFrame(100 + i));
    PacketParser parser;
    Collector c;
    parser.feed(stream.data(), stream.size(), c.handler());
    ASSERT_EQ(c.payloads.size(), 25u);
    EXPECT_EQ(c.speeds().front(), 100);
    EXPECT_EQ(c.speeds().back(), 124);
    EXPECT_EQ(parser.stats().bad_checksums, 1u);
}

TEST(KobukiPacketParser, ImpossibleLengthIsMalformed) {
    Bytes stream{0xAA, 0x55, 0x00, 0xAA, 0x55, 0x02, 0x01, 0x02};
    append(stream, testFrame(7));
    PacketParser parser;
    Collector c;
    parser.feed(stream.data(), stream.size(), c.handler());
    EXPECT_EQ(c.speeds(), (std::vector<int>{7}));
    EXPECT_EQ(parser.stats().malformed, 2u);
}

TEST(KobukiPacketParser, RandomBytesNeverCrashAndBufferStaysBounded) {
    std::mt19937 rng(1234);
    std::uniform_int_distribution<int> byte(0, 255), chunk(1, 97), coin(0, 9);
    PacketParser parser;
    Collector c;
    std::size_t inserted = 0;
    for (int round = 0; round < 3000; ++round) {
        Bytes data(chunk(rng));
        for (auto& b : data) b = std::uint8_t(coin(rng) == 0 ? 0xAA : byte(rng));
        if (coin(rng) == 0) {  // sprinkle valid frames among the noise
            append(data, testFrame(round));
            ++inserted;
        }
        parser.feed(data.data(), data.size(), c.handler());
        ASSERT_LE(parser.buffered(), 3u + 255u + 1u);
    }
    // Noise may hide a few frames inside a long false header, but most must come through.
    EXPECT_GE(c.speeds().size(), inserted * 8 / 10);
    EXPECT_GT(parser.stats().bad_checksums, 0u);
    EXPECT_GT(parser.stats().discarded_bytes, 10000u);
}
