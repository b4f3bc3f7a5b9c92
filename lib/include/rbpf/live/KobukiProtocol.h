#pragma once
// Kobuki serial protocol (HARDWARE.md section 1): framing, the feedback sub-payloads the base
// streams and the command sub-payloads the host sends. Pure functions, no I/O, thread-safe.
// All multi-byte fields are little-endian on the wire.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rbpf::live::kobuki {

using Bytes = std::vector<std::uint8_t>;

constexpr std::uint8_t kHeader0 = 0xAA;
constexpr std::uint8_t kHeader1 = 0x55;
constexpr std::size_t kMinPayload = 3;  ///< LENGTH below this is malformed (HARDWARE.md 1.2)

/// Feedback sub-payload IDs (base -> host), HARDWARE.md 1.3.
enum class FeedbackId : std::uint8_t {
    BasicSensorData = 1,
    DockingIr = 3,
    Inertia = 4,
    CliffPsd = 5,
    Current = 6,
    HardwareVersion = 10,
    FirmwareVersion = 11,
    RawGyro = 13,
    GpInput = 16,
    UniqueDeviceId = 19,
    ControllerInfo = 21,
};

/// Command sub-payload IDs (host -> base), HARDWARE.md 1.4.
enum class CommandId : std::uint8_t {
    BaseControl = 1,
    Sound = 3,
    SoundSequence = 4,
    RequestExtra = 9,
    ChangeFrame = 10,
    RequestEeprom = 11,
    GpOutput = 12,
    SetControllerGain = 13,
    GetControllerGain = 14,
};

/// Request Extra flags.
constexpr std::uint16_t kRequestHardwareVersion = 0x01;
constexpr std::uint16_t kRequestFirmwareVersion = 0x02;
constexpr std::uint16_t kRequestUdid = 0x08;
constexpr std::uint16_t kRequestAllVersionInfo = 0x0B;  ///< what the driver always sends

// ---- feedback data ---------------------------------------------------------------------

/// ID 1, LEN 15.
struct BasicSensorData {
    std::uint16_t timestamp_ms = 0;  ///< firmware ms, wraps at 65535
    std::uint8_t bumper = 0;         ///< 0x01 right, 0x02 centre, 0x04 left
    std::uint8_t wheel_drop = 0;     ///< 0x01 right, 0x02 left
    std::uint8_t cliff = 0;          ///< 0x01 right, 0x02 centre, 0x04 left
    std::uint16_t left_encoder = 0;  ///< accumulated ticks, wraps 0..65535
    std::uint16_t right_encoder = 0;
    std::int8_t left_pwm = 0;
    std::int8_t right_pwm = 0;
    std::uint8_t buttons = 0;
    std::uint8_t charger = 0;       ///< 0, 2, 6, 18, 22 (HARDWARE.md 1.3)
    std::uint8_t battery_dv = 0;    ///< voltage in 0.1 V
    std::uint8_t over_current = 0;  ///< 0x01 left, 0x02 right
};

/// ID 3, LEN 3.
struct DockingIr {
    std::uint8_t right = 0, central = 0, left = 0;
};

/// ID 4, LEN 7 (3 unused trailing bytes).
struct Inertia {
    std::int16_t angle_cdeg = 0;       ///< heading in 0.01 deg
    std::int16_t angle_rate_cdeg = 0;  ///< yaw rate in 0.01 deg/s
    double angleRad() const;
    double rateRadPerSec() const;
};

/// ID 5, LEN 6: ADC 0..4095.
struct CliffPsd {
    std::uint16_t right = 0, central = 0, left = 0;
};

/// ID 6, LEN 2: motor currents in 10 mA.
struct MotorCurrent {
    std::uint8_t left = 0, right = 0;
};

/// IDs 10 and 11: a version 0x00MMmmpp. Legacy 2-byte codes are mapped on decode.
struct Version {
    std::uint8_t major = 0, minor = 0, patch = 0;
    std::uint32_t code() const { return (std::uint32_t(major) << 16) | (minor << 8) | patch; }
    std::string text() const;  ///< "1.2.0"
    bool operator==(const Version& o) const {
        return major == o.major && minor == o.minor && patch == o.patch;
    }
};

/// ID 13: raw 3-axis gyro samples (raw unit 0.00875 deg/s, axes rotated 90 deg).
struct RawGyro {
    std::uint8_t frame_id = 0;
    std::vector<std::array<std::uint16_t, 3>> samples;
};

/// ID 16, LEN 16.
struct GpInput {
    std::uint16_t digital_in = 0;
    std::array<std::uint16_t, 4> analog{};
};

/// ID 19, LEN 12.
struct UniqueDeviceId {
    std::uint32_t udid0 = 0, udid1 = 0, udid2 = 0;
    std::string text() const;  ///< "XXXXXXXX-XXXXXXXX-XXXXXXXX" in hex
    bool operator==(const UniqueDeviceId& o) const {
        return udid0 == o.udid0 && udid1 == o.udid1 && udid2 == o.udid2;
    }
};

/// ID 21, LEN 13; gains are value x 1000. Also the data of command 13 (Set Controller Gain).
struct ControllerGains {
    std::uint8_t type = 0;  ///< 0 factory, 1 user
    std::uint32_t p = 100000, i = 100, d = 2000;
};

/// Everything one feedback payload carried; absent sub-payloads stay empty.
struct Feedback {
    std::optional<BasicSensorData> basic;
    std::optional<DockingIr> docking_ir;
    std::optional<Inertia> inertia;
    std::optional<CliffPsd> cliff_psd;
    std::optional<MotorCurrent> current;
    std::optional<Version> hardware_version;
    std::optional<Version> firmware_version;
    std::optional<RawGyro> raw_gyro;
    std::optional<GpInput> gp_input;
    std::optional<UniqueDeviceId> udid;
    std::optional<ControllerGains> controller_info;
    std::size_t unknown_sub_payloads = 0;  ///< skipped by their LEN byte
};

// ---- commands ---------------------------------------------------------------------------

/// Command 1: speed of the outer wheel [mm/s], turn radius [mm] (0 straight, 1 in place,
/// positive = centre to the left). See KobukiKinematics.h for the mapping from (v, w).
struct BaseControl {
    std::int16_t speed_mm_s = 0;
    std::int16_t radius_mm = 0;
    bool operator==(const BaseControl& o) const {
        return speed_mm_s == o.speed_mm_s && radius_mm == o.radius_mm;
    }
};

/// Command 3: note = 1 / (f * 0.00000275), duration in ms.
struct Sound {
    std::uint16_t note = 0;
    std::uint8_t duration_ms = 0;
};

/// Everything one command payload carried (what the simulated base sees).
struct Commands {
    std::optional<BaseControl> base_control;
    std::optional<Sound> sound;
    std::optional<std::uint8_t> sound_sequence;
    std::optional<std::uint16_t> request_extra;
    std::optional<std::uint8_t> change_frame;
    std::optional<std::uint8_t> request_eeprom;
    std::optional<std::uint16_t> gp_output;
    std::optional<ControllerGains> set_controller_gain;
    bool get_controller_gain = false;
    std::size_t unknown_sub_payloads = 0;
};

/// Sound frequency [Hz] to the note field of command 3.
std::uint16_t soundNote(double frequency_hz);

// ---- framing ----------------------------------------------------------------------------

/// XOR of `n` bytes (the LENGTH byte and the payload give the checksum).
std::uint8_t xorBytes(const std::uint8_t* data, std::size_t n);

/// AA 55 LENGTH payload CHECKSUM. Throws rbpf::IoError when the payload is shorter than
/// kMinPayload or longer than 255 bytes.
Bytes frame(const Bytes& payload);

/// Sub-payload serialisers: [ID][LEN][DATA], to concatenate into a payload.
Bytes encodeBaseControl(const BaseControl& c);
Bytes encodeSound(const Sound& s);
Bytes encodeSoundSequence(std::uint8_t sequence);
Bytes encodeRequestExtra(std::uint16_t flags);
Bytes encodeChangeFrame(std::uint8_t frame_id);
Bytes encodeRequestEeprom(std::uint8_t frame_id);
Bytes encodeGpOutput(std::uint16_t bits);
Bytes encodeSetControllerGain(const ControllerGains& g);
Bytes encodeGetControllerGain();

Bytes encodeBasicSensorData(const BasicSensorData& d);
Bytes encodeDockingIr(const DockingIr& d);
Bytes encodeInertia(const Inertia& d);
Bytes encodeCliffPsd(const CliffPsd& d);
Bytes encodeCurrent(const MotorCurrent& d);
Bytes encodeHardwareVersion(const Version& v);
Bytes encodeFirmwareVersion(const Version& v);
/// Throws rbpf::IoError when there are more samples than fit in one sub-payload (42).
Bytes encodeRawGyro(const RawGyro& d);
Bytes encodeGpInput(const GpInput& d);
Bytes encodeUniqueDeviceId(const UniqueDeviceId& d);
Bytes encodeControllerInfo(const ControllerGains& g);

/// Decodes a feedback payload (no header/length/checksum). Unknown IDs are skipped by LEN.
/// Returns false when the payload is malformed (a sub-payload runs past the end, or a known ID
/// has a LEN it cannot have); `error` then says which, and `out` keeps what decoded before it.
bool decodeFeedback(const std::uint8_t* payload, std::size_t n, Feedback& out,
                    std::string* error = nullptr);

/// The same for a command payload.
bool decodeCommands(const std::uint8_t* payload, std::size_t n, Commands& out,
                    std::string* error = nullptr);

/// Maps a legacy 2-byte version code (123, 110/10100, 111/10101, 104) to a Version;
/// other values are split as decimal MMmmpp.
Version versionFromLegacy(std::uint16_t code);

}  // namespace rbpf::live::kobuki
