#include <rbpf/core/Errors.h>
#include <rbpf/live/KobukiProtocol.h>

#include <cmath>
#include <cstdio>

namespace rbpf::live::kobuki {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Little-endian sub-payload builder (HARDWARE.md 1.2: LSB first).
class Writer {
   public:
    Writer(std::uint8_t id, std::uint8_t len) {
        bytes_.reserve(2u + len);
        bytes_.push_back(id);
        bytes_.push_back(len);
    }
    Writer& u8(std::uint8_t v) {
        bytes_.push_back(v);
        return *this;
    }
    Writer& u16(std::uint16_t v) {
        bytes_.push_back(std::uint8_t(v & 0xFF));
        bytes_.push_back(std::uint8_t(v >> 8));
        return *this;
    }
    Writer& u32(std::uint32_t v) {
        for (int k = 0; k < 4; ++k) bytes_.push_back(std::uint8_t((v >> (8 * k)) & 0xFF));
        return *this;
    }
    Bytes done() { return std::move(bytes_); }

   private:
    Bytes bytes_;
};

// Bounds are checked once per sub-payload by the caller, so reads here are unchecked.
struct Reader {
    const std::uint8_t* p;
    std::uint8_t u8() { return *p++; }
    std::uint16_t u16() {
        const std::uint16_t v = std::uint16_t(p[0] | (p[1] << 8));
        p += 2;
        return v;
    }
    std::uint32_t u32() {
        const std::uint32_t v = std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) |
                                (std::uint32_t(p[2]) << 16) | (std::uint32_t(p[3]) << 24);
        p += 4;
        return v;
    }
};

Version versionFromCode(std::uint32_t code) {
    Version v;
    v.patch = std::uint8_t(code & 0xFF);
    v.minor = std::uint8_t((code >> 8) & 0xFF);
    v.major = std::uint8_t((code >> 16) & 0xFF);
    return v;
}

bool decodeVersion(Reader& r, std::uint8_t len, Version& out) {
    if (len == 4) {
        out = versionFromCode(r.u32());
        return true;
    }
    if (len == 2) {
        out = versionFromLegacy(r.u16());
        return true;
    }
    return false;
}

ControllerGains readGains(Reader& r) {
    ControllerGains g;
    g.type = r.u8();
    g.p = r.u32();
    g.i = r.u32();
    g.d = r.u32();
    return g;
}

bool fail(std::string* error, const std::string& message) {
    if (error) *error = message;
    return false;
}

std::string badLen(std::uint8_t id, std::uint8_t len) {
    return "sub-payload id " + std::to_string(id) + " has length " + std::to_string(len);
}

// Walks [ID][LEN][DATA] records; `handle(id, len, reader)` returns false for an impossible
// LEN, true otherwise (unknown IDs are the caller's to count).
template <typename Handler>
bool walk(const std::uint8_t* payload, std::size_t n, std::string* error, Handler handle) {
    std::size_t at = 0;
    while (at < n) {
        if (n - at < 2)
            return fail(error, "truncated sub-payload header at byte " + std::to_string(at));
        const std::uint8_t id = payload[at], len = payload[at + 1];
        if (n - at - 2 < len)
            return fail(error, "sub-payload id " + std::to_string(id) + " runs past the payload");
        Reader r{payload + at + 2};
        if (!handle(id, len, r)) return fail(error, badLen(id, len));
        at += 2u + len;
    }
    return true;
}

}  // namespace

double Inertia::angleRad() const { return angle_cdeg / 100.0 * kPi / 180.0; }
double Inertia::rateRadPerSec() const { return angle_rate_cdeg / 100.0 * kPi / 180.0; }

std::string Version::text() const {
    return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
}

std::string UniqueDeviceId::text() const {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%08X-%08X-%08X", unsigned(udid0), unsigned(udid1),
                  unsigned(udid2));
    return buf;
}

Version versionFromLegacy(std::uint16_t code) {
    switch (code) {
        case 123:
            return Version{1, 0, 0};
        case 110:
        case 10100:
            return Version{1, 1, 0};
        case 111:
        case 10101:
            return Version{1, 1, 1};
        case 104:
            return Version{1, 0, 4};
        default:
            return Version{std::uint8_t(code / 10000), std::uint8_t((code / 100) % 100),
                           std::uint8_t(code % 100)};
    }
}

std::uint16_t soundNote(double frequency_hz) {
    if (!(frequency_hz > 0.0)) return 0;
    const double note = 1.0 / (frequency_hz * 0.00000275);
    return note >= 65535.0 ? std::uint16_t(65535) : std::uint16_t(std::lround(note));
}

std::uint8_t xorBytes(const std::uint8_t* data, std::size_t n) {
    std::uint8_t x = 0;
    for (std::size_t k = 0; k < n; ++k) x ^= data[k];
    return x;
}

Bytes frame(const Bytes& payload) {
    if (payload.size() < kMinPayload || payload.size() > 255)
        throw IoError("kobuki frame: payload of " + std::to_string(payload.size()) +
                      " bytes (must be 3..255)");
    Bytes out;
    out.reserve(payload.size() + 4);
    out.push_back(kHeader0);
    out.push_back(kHeader1);
    out.push_back(std::uint8_t(payload.size()));
    out.insert(out.end(), payload.begin(), payload.end());
    // Checksum covers LENGTH and the payload (HARDWARE.md 1.2).
    out.push_back(xorBytes(out.data() + 2, out.size() - 2));
    return out;
}

// ---- commands ---------------------------------------------------------------------------

Bytes encodeBaseControl(const BaseControl& c) {
    return Writer(std::uint8_t(CommandId::BaseControl), 4)
        .u16(std::uint16_t(c.speed_mm_s))
        .u16(std::uint16_t(c.radius_mm))
        .done();
}
Bytes encodeSound(const Sound& s) {
    return Writer(std::uint8_t(CommandId::Sound), 3).u16(s.note).u8(s.duration_ms).done();
}
Bytes encodeSoundSequence(std::uint8_t sequence) {
    return Writer(std::uint8_t(CommandId::SoundSequence), 1).u8(sequence).done();
}
Bytes encodeRequestExtra(std::uint16_t flags) {
    return Writer(std::uint8_t(CommandId::RequestExtra), 2).u16(flags).done();
}
Bytes encodeChangeFrame(std::uint8_t frame_id) {
    return Writer(std::uint8_t(CommandId::ChangeFrame), 1).u8(frame_id).done();
}
Bytes encodeRequestEeprom(std::uint8_t frame_id) {
    return Writer(std::uint8_t(CommandId::RequestEeprom), 1).u8(frame_id).done();
}
Bytes encodeGpOutput(std::uint16_t bits) {
    return Writer(std::uint8_t(CommandId::GpOutput), 2).u16(bits).done();
}
Bytes encodeSetControllerGain(const ControllerGains& g) {
    return Writer(std::uint8_t(CommandId::SetControllerGain), 13)
        .u8(g.type)
        .u32(g.p)
        .u32(g.i)
        .u32(g.d)
        .done();
}
Bytes encodeGetControllerGain() {
    return Writer(std::uint8_t(CommandId::GetControllerGain), 1).u8(0).done();
}

// ---- feedback ---------------------------------------------------------------------------

Bytes encodeBasicSensorData(const BasicSensorData& d) {
    return Writer(std::uint8_t(FeedbackId::BasicSensorData), 15)
        .u16(d.timestamp_ms)
        .u8(d.bumper)
        .u8(d.wheel_drop)
        .u8(d.cliff)
        .u16(d.left_encoder)
        .u16(d.right_encoder)
        .u8(std::uint8_t(d.left_pwm))
        .u8(std::uint8_t(d.right_pwm))
        .u8(d.buttons)
        .u8(d.charger)
        .u8(d.battery_dv)
        .u8(d.over_current)
        .done();
}
Bytes encodeDockingIr(const DockingIr& d) {
    return Writer(std::uint8_t(FeedbackId::DockingIr), 3)
        .u8(d.right)
        .u8(d.central)
        .u8(d.left)
        .done();
}
Bytes encodeInertia(const Inertia& d) {
    return Writer(std::uint8_t(FeedbackId::Inertia), 7)
        .u16(std::uint16_t(d.angle_cdeg))
        .u16(std::uint16_t(d.angle_rate_cdeg))
        .u8(0)
        .u8(0)
        .u8(0)
        .done();
}
Bytes encodeCliffPsd(const CliffPsd& d) {
    return Writer(std::uint8_t(FeedbackId::CliffPsd), 6)
        .u16(d.right)
        .u16(d.central)
        .u16(d.left)
        .done();
}
Bytes encodeCurrent(const MotorCurrent& d) {
    return Writer(std::uint8_t(FeedbackId::Current), 2).u8(d.left).u8(d.right).done();
}
Bytes encodeHardwareVersion(const Version& v) {
    return Writer(std::uint8_t(FeedbackId::HardwareVersion), 4).u32(v.code()).done();
}
Bytes encodeFirmwareVersion(const Version& v) {
    return Writer(std::uint8_t(FeedbackId::FirmwareVersion), 4).u32(v.code()).done();
}
Bytes encodeRawGyro(const RawGyro& d) {
    if (d.samples.size() > 42)
        throw IoError("kobuki raw gyro: " + std::to_string(d.samples.size()) +
                      " samples do not fit one sub-payload (max 42)");
    const auto n = std::uint8_t(d.samples.size());
    Writer w(std::uint8_t(FeedbackId::RawGyro), std::uint8_t(2 + 6 * n));
    w.u8(d.frame_id).u8(std::uint8_t(3 * n));
    for (const auto& s : d.samples) w.u16(s[0]).u16(s[1]).u16(s[2]);
    return w.done();
}
Bytes encodeGpInput(const GpInput& d) {
    Writer w(std::uint8_t(FeedbackId::GpInput), 16);
    w.u16(d.digital_in);
    for (auto a : d.analog) w.u16(a);
    return w.u16(0).u16(0).u16(0).done();
}
Bytes encodeUniqueDeviceId(const UniqueDeviceId& d) {
    return Writer(std::uint8_t(FeedbackId::UniqueDeviceId), 12)
        .u32(d.udid0)
        .u32(d.udid1)
        .u32(d.udid2)
        .done();
}
Bytes encodeControllerInfo(const ControllerGains& g) {
    return Writer(std::uint8_t(FeedbackId::ControllerInfo), 13)
        .u8(g.type)
        .u32(g.p)
        .u32(g.i)
        .u32(g.d)
        .done();
}

bool decodeFeedback(const std::uint8_t* payload, std::size_t n, Feedback& out, std::string* error) {
    return walk(payload, n, error, [&out](std::uint8_t id, std::uint8_t len, Reader& r) {
        switch (FeedbackId(id)) {
            case FeedbackId::BasicSensorData: {
                if (len != 15) return false;
                BasicSensorData d;
                d.timestamp_ms = r.u16();
                d.bumper = r.u8();
                d.wheel_drop = r.u8();
                d.cliff = r.u8();
                d.left_encoder = r.u16();
                d.right_encoder = r.u16();
                d.left_pwm = std::int8_t(r.u8());
                d.right_pwm = std::int8_t(r.u8());
                d.buttons = r.u8();
                d.charger = r.u8();
                d.battery_dv = r.u8();
                d.over_current = r.u8();
                out.basic = d;
                return true;
            }
            case FeedbackId::DockingIr: {
                if (len != 3) return false;
                DockingIr d;
                d.right = r.u8();
                d.central = r.u8();
                d.left = r.u8();
                out.docking_ir = d;
                return true;
            }
            case FeedbackId::Inertia: {
                if (len != 7) return false;
                Inertia d;
                d.angle_cdeg = std::int16_t(r.u16());
                d.angle_rate_cdeg = std::int16_t(r.u16());
                out.inertia = d;
                return true;
            }
            case FeedbackId::CliffPsd: {
                if (len != 6) return false;
                CliffPsd d;
                d.right = r.u16();
                d.central = r.u16();
                d.left = r.u16();
                out.cliff_psd = d;
                return true;
            }
            case FeedbackId::Current: {
                if (len != 2) return false;
                MotorCurrent d;
                d.left = r.u8();
                d.right = r.u8();
                out.current = d;
                return true;
            }
            case FeedbackId::HardwareVersion: {
                Version v;
                if (!decodeVersion(r, len, v)) return false;
                out.hardware_version = v;
                return true;
            }
            case FeedbackId::FirmwareVersion: {
                Version v;
                if (!decodeVersion(r, len, v)) return false;
                out.firmware_version = v;
                return true;
            }
            case FeedbackId::RawGyro: {
                if (len < 2) return false;
                RawGyro d;
                d.frame_id = r.u8();
                const std::uint8_t followed = r.u8();
                // followed counts u16 values, three per sample (HARDWARE.md 1.3).
                if (len != 2 + 2 * followed || followed % 3 != 0) return false;
                for (int k = 0; k < followed / 3; ++k) {
                    std::array<std::uint16_t, 3> s{};
                    s[0] = r.u16();
                    s[1] = r.u16();
                    s[2] = r.u16();
                    d.samples.push_back(s);
                }
                out.raw_gyro = std::move(d);
                return true;
            }
            case FeedbackId::GpInput: {
                if (len != 16) return false;
                GpInput d;
                d.digital_in = r.u16();
                for (auto& a : d.analog) a = r.u16();
                out.gp_input = d;
                return true;
            }
            case FeedbackId::UniqueDeviceId: {
                if (len != 12) return false;
                UniqueDeviceId d;
                d.udid0 = r.u32();
                d.udid1 = r.u32();
                d.udid2 = r.u32();
                out.udid = d;
                return true;
            }
            case FeedbackId::ControllerInfo: {
                if (len != 13) return false;
                out.controller_info = readGains(r);
                return true;
            }
        }
        ++out.unknown_sub_payloads;
        return true;
    });
}

bool decodeCommands(const std::uint8_t* payload, std::size_t n, Commands& out, std::string* error) {
    return walk(payload, n, error, [&out](std::uint8_t id, std::uint8_t len, Reader& r) {
        switch (CommandId(id)) {
            case CommandId::BaseControl: {
                if (len != 4) return false;
                BaseControl c;
                c.speed_mm_s = std::int16_t(r.u16());
                c.radius_mm = std::int16_t(r.u16());
                out.base_control = c;
                return true;
            }
            case CommandId::Sound: {
                if (len != 3) return false;
                Sound s;
                s.note = r.u16();
                s.duration_ms = r.u8();
                out.sound = s;
                return true;
            }
            case CommandId::SoundSequence:
                if (len != 1) return false;
                out.sound_sequence = r.u8();
                return true;
            case CommandId::RequestExtra:
                if (len != 2) return false;
                out.request_extra = r.u16();
                return true;
            case CommandId::ChangeFrame:
                if (len != 1) return false;
                out.change_frame = r.u8();
                return true;
            case CommandId::RequestEeprom:
                if (len != 1) return false;
                out.request_eeprom = r.u8();
                return true;
            case CommandId::GpOutput:
                if (len != 2) return false;
                out.gp_output = r.u16();
                return true;
            case CommandId::SetControllerGain:
                if (len != 13) return false;
                out.set_controller_gain = readGains(r);
                return true;
            case CommandId::GetControllerGain:
                if (len != 1) return false;
                out.get_controller_gain = true;
                return true;
        }
        ++out.unknown_sub_payloads;
        return true;
    });
}

}  // namespace rbpf::live::kobuki
