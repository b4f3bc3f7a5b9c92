// Fuzz targets for the device codecs: the bytes as they arrive on a serial port or socket, fed
// in uneven chunks (as reads return them) to the frame finders, each frame to its decoder. A
// decoder may reject anything; what it accepts must encode back to the same frame.
#include "Targets.h"

#include <rbpf/live/ColaProtocol.h>
#include <rbpf/live/KobukiPacketParser.h>
#include <rbpf/live/KobukiProtocol.h>
#include <rbpf/live/Lms2xxProtocol.h>
#include <rbpf/live/ScipProtocol.h>
#include <rbpf/live/ScipSimulator.h>

#include <algorithm>
#include <string>

namespace rbpf::fuzz {

namespace {

/// Calls `feed(chunk, n)` over the input in chunks of 1..32 bytes, the sizes taken from the
/// input itself so the fuzzer explores how frames straddle reads.
template <class Feed>
void feedInChunks(const std::uint8_t* data, std::size_t size, Feed&& feed) {
    std::size_t pos = 0;
    while (pos < size) {
        const std::size_t n = std::min<std::size_t>(size - pos, 1 + data[pos] % 32);
        feed(data + pos, n);
        pos += n;
    }
}

}  // namespace

int kobukiPackets(const std::uint8_t* data, std::size_t size) {
    using namespace live::kobuki;
    PacketParser parser;
    std::size_t payloads = 0;
    feedInChunks(data, size, [&](const std::uint8_t* chunk, std::size_t n) {
        parser.feed(chunk, n, [&](const std::uint8_t* payload, std::size_t len) {
            ++payloads;
            Feedback feedback;
            std::string error;
            if (!decodeFeedback(payload, len, feedback, &error))
                require(!error.empty(), "a rejected feedback payload says why");
            Commands commands;
            error.clear();
            if (!decodeCommands(payload, len, commands, &error))
                require(!error.empty(), "a rejected command payload says why");
        });
    });
    require(parser.stats().packets == payloads, "every valid frame is counted once");
    require(parser.buffered() <= size, "the parser buffers no more than it was fed");
    return 0;
}

int scipCommands(const std::uint8_t* data, std::size_t size) {
    using namespace live;
    ScipSimulator sensor({});
    const std::string text(reinterpret_cast<const char*>(data), size);
    std::size_t begin = 0;
    while (begin <= text.size()) {
        std::size_t end = text.find('\n', begin);
        if (end == std::string::npos) end = text.size();
        const std::string line = text.substr(begin, end - begin);
        const std::string reply = sensor.reply(line);
        // Every reply echoes the command and ends with the empty line; each line's last
        // character is its checksum.
        require(reply.compare(0, line.size(), line) == 0, "a reply starts with its echo");
        require(reply.size() >= line.size() + 2 && reply.compare(reply.size() - 2, 2, "\n\n") == 0,
                "a reply ends with an empty line");
        begin = end + 1;
    }
    // The 6-bit character encodings invert for every value they can hold.
    if (size >= 4) {
        const std::uint32_t v =
            (std::uint32_t{data[0]} << 16 | std::uint32_t{data[1]} << 8 | data[2]) & 0x3FFFF;
        require(scip::decode(scip::encode3(v), 0, 3) == v, "decode(encode3(v)) == v");
    }
    return 0;
}

int sickCola(const std::uint8_t* data, std::size_t size) {
    using namespace live::cola;
    FrameSplitter splitter(512);
    feedInChunks(data, size, [&](const std::uint8_t* chunk, std::size_t n) {
        splitter.feed(reinterpret_cast<const char*>(chunk), n);
        while (auto body = splitter.next()) {
            require(body->size() <= 512, "no body longer than the splitter's limit");
            const auto telegram = parseTelegram(*body);
            if (!telegram) continue;
            if (const auto config = parseScanConfig(*telegram))
                require(config->frequency > 0 && config->resolution > 0 &&
                            config->stop_angle >= config->start_angle,
                        "an accepted scan configuration is usable");
            if (const auto scan = parseScanData(*body)) {
                const auto again = parseScanData(scanData(*scan));
                require(again && again->ranges_mm == scan->ranges_mm &&
                            again->scan_counter == scan->scan_counter,
                        "an accepted scan telegram encodes back to itself");
            }
        }
    });
    return 0;
}

int sickLms2xx(const std::uint8_t* data, std::size_t size) {
    using namespace live::lms2xx;
    FrameSplitter splitter(1024);
    feedInChunks(data, size, [&](const std::uint8_t* chunk, std::size_t n) {
        splitter.feed(chunk, n);
        while (auto frame = splitter.next()) {
            require(frame->payload.size() <= 1024, "no payload longer than the splitter's limit");
            if (const auto scan = parseScanPayload(frame->payload)) {
                const auto again = parseScanPayload(scanPayload(*scan));
                require(again && again->ranges == scan->ranges && again->mm_mode == scan->mm_mode,
                        "an accepted scan payload encodes back to itself");
            }
        }
    });
    return 0;
}

}  // namespace rbpf::fuzz
