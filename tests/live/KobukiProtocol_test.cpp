// Codec tests against the example frames of HARDWARE.md 1.4 (byte for byte) and round trips of
// every sub-payload.
#include <rbpf/core/Errors.h>
#include <rbpf/live/KobukiKinematics.h>
#include <rbpf/live/KobukiProtocol.h>

#include <gtest/gtest.h>

#include <random>

using namespace rbpf::live::kobuki;

namespace {
Bytes concat(std::initializer_list<Bytes> parts) {
    Bytes out;
    for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
    return out;
}
}  // namespace

TEST(KobukiProtocol, BaseControlExampleFrames) {
    EXPECT_EQ(frame(encodeBaseControl({100, 0})),
              (Bytes{0xAA, 0x55, 0x06, 0x01, 0x04, 0x64, 0x00, 0x00, 0x00, 0x67}));
    EXPECT_EQ(frame(encodeBaseControl({-115, 1})),
              (Bytes{0xAA, 0x55, 0x06, 0x01, 0x04, 0x8D, 0xFF, 0x01, 0x00, 0x70}));
    // The same two frames from body velocities, as the driver computes them.
    EXPECT_EQ(baseControlFromVelocity(0.1, 0.0), (BaseControl{100, 0}));
    EXPECT_EQ(baseControlFromVelocity(0.0, -1.0), (BaseControl{-115, 1}));
}

TEST(KobukiProtocol, RequestFrames) {
    EXPECT_EQ(frame(encodeRequestExtra(kRequestAllVersionInfo)),
              (Bytes{0xAA, 0x55, 0x04, 0x09, 0x02, 0x0B, 0x00, 0x04}));
    EXPECT_EQ(frame(encodeGetControllerGain()), (Bytes{0xAA, 0x55, 0x03, 0x0E, 0x01, 0x00, 0x0C}));
}

TEST(KobukiProtocol, FeedbackExampleEncodesAndDecodes) {
    const Bytes expected{0xAA, 0x55, 0x1A, 0x01, 0x0F, 0xE8, 0x03, 0x00, 0x00, 0x00,
                         0x64, 0x00, 0xFA, 0xFF, 0x00, 0x00, 0x00, 0x00, 0xA5, 0x00,
                         0x04, 0x07, 0x28, 0x23, 0x00, 0x00, 0x00, 0x00, 0x00, 0x33};
    BasicSensorData b;
    b.timestamp_ms = 1000;
    b.left_encoder = 100;
    b.right_encoder = 65530;
    b.battery_dv = 165;
    Inertia in;
    in.angle_cdeg = 9000;
    EXPECT_EQ(frame(concat({encodeBasicSensorData(b), encodeInertia(in)})), expected);

    Feedback fb;
    std::string err;
    ASSERT_TRUE(decodeFeedback(expected.data() + 3, expected[2], fb, &err)) << err;
    ASSERT_TRUE(fb.basic && fb.inertia);
    EXPECT_EQ(fb.basic->timestamp_ms, 1000);
    EXPECT_EQ(fb.basic->left_encoder, 100);
    EXPECT_EQ(fb.basic->right_encoder, 65530);
    EXPECT_EQ(fb.basic->battery_dv, 165);
    EXPECT_NEAR(fb.inertia->angleRad(), 3.14159265358979 / 2, 1e-12);
    EXPECT_FALSE(fb.docking_ir || fb.udid || fb.hardware_version);
}

TEST(KobukiProtocol, EveryFeedbackSubPayloadRoundTrips) {
    BasicSensorData b{0xFFFE, 0x04, 0x02, 0x01, 0x1234, 0xFEDC, -5, 7, 0x04, 22, 132, 0x02};
    RawGyro g{9, {{1, 2, 3}, {0xFFFF, 0x8000, 17}}};
    GpInput gp{0x000F, {1, 2, 4095, 4}};
    ControllerGains gains{1, 123456, 789, 4000};
    const Bytes payload = concat(
        {encodeBasicSensorData(b), encodeDockingIr({1, 0x08, 0x20}), encodeInertia({-17999, -300}),
         encodeCliffPsd({10, 2000, 4095}), encodeCurrent({3, 250}),
         encodeHardwareVersion({1, 0, 4}), encodeFirmwareVersion({1, 2, 0}), encodeRawGyro(g),
         encodeGpInput(gp), encodeUniqueDeviceId({1, 0xDEADBEEF, 3}), encodeControllerInfo(gains)});
    Feedback fb;
    std::string err;
    ASSERT_TRUE(decodeFeedback(payload.data(), payload.size(), fb, &err)) << err;
    ASSERT_TRUE(fb.basic);
    EXPECT_EQ(fb.basic->timestamp_ms, 0xFFFE);
    EXPECT_EQ(fb.basic->bumper, 0x04);
    EXPECT_EQ(fb.basic->wheel_drop, 0x02);
    EXPECT_EQ(fb.basic->cliff, 0x01);
    EXPECT_EQ(fb.basic->left_encoder, 0x1234);
    EXPECT_EQ(fb.basic->right_encoder, 0xFEDC);
    EXPECT_EQ(fb.basic->left_pwm, -5);
    EXPECT_EQ(fb.basic->right_pwm, 7);
    EXPECT_EQ(fb.basic->charger, 22);
    EXPECT_EQ(fb.basic->battery_dv, 132);
    EXPECT_EQ(fb.basic->over_current, 0x02);
    ASSERT_TRUE(fb.docking_ir);
    EXPECT_EQ(fb.docking_ir->central, 0x08);
    EXPECT_EQ(fb.docking_ir->left, 0x20);
    ASSERT_TRUE(fb.inertia);
    EXPECT_EQ(fb.inertia->angle_cdeg, -17999);
    EXPECT_EQ(fb.inertia->angle_rate_cdeg, -300);
    ASSERT_TRUE(fb.cliff_psd);
    EXPECT_EQ(fb.cliff_psd->left, 4095);
    ASSERT_TRUE(fb.current);
    EXPECT_EQ(fb.current->right, 250);
    ASSERT_TRUE(fb.hardware_version && fb.firmware_version);
    EXPECT_EQ(fb.hardware_version->text(), "1.0.4");
    EXPECT_EQ(fb.firmware_version->code(), 0x010200u);
    ASSERT_TRUE(fb.raw_gyro);
    EXPECT_EQ(fb.raw_gyro->frame_id, 9);
    ASSERT_EQ(fb.raw_gyro->samples.size(), 2u);
    EXPECT_EQ(fb.raw_gyro->samples[1][1], 0x8000);
    ASSERT_TRUE(fb.gp_input);
    EXPECT_EQ(fb.gp_input->digital_in, 0x000F);
    EXPECT_EQ(fb.gp_input->analog[2], 4095);
    ASSERT_TRUE(fb.udid);
    EXPECT_EQ(fb.udid->text(), "00000001-DEADBEEF-00000003");
    ASSERT_TRUE(fb.controller_info);
    EXPECT_EQ(fb.controller_info->p, 123456u);
    EXPECT_EQ(fb.controller_info->d, 4000u);
    EXPECT_EQ(fb.unknown_sub_payloads, 0u);
}

TEST(KobukiProtocol, FirmwareVersionBytesAsHardwareMdStates) {
    // FW 0x00010200 goes out as 00 02 01 00.
    EXPECT_EQ(encodeFirmwareVersion({1, 2, 0}), (Bytes{11, 4, 0x00, 0x02, 0x01, 0x00}));
}

TEST(KobukiProtocol, LegacyVersionCodes) {
    EXPECT_EQ(versionFromLegacy(123), (Version{1, 0, 0}));
    EXPECT_EQ(versionFromLegacy(110), (Version{1, 1, 0}));
    EXPECT_EQ(versionFromLegacy(10100), (Version{1, 1, 0}));
    EXPECT_EQ(versionFromLegacy(111), (Version{1, 1, 1}));
    EXPECT_EQ(versionFromLegacy(10101), (Version{1, 1, 1}));
    EXPECT_EQ(versionFromLegacy(104), (Version{1, 0, 4}));
    const Bytes legacy{10, 2, 104, 0, 11, 2, 0x75, 0x27};  // HW 104, FW 10101
    Feedback fb;
    ASSERT_TRUE(decodeFeedback(legacy.data(), legacy.size(), fb));
    EXPECT_EQ(*fb.hardware_version, (Version{1, 0, 4}));
    EXPECT_EQ(*fb.firmware_version, (Version{1, 1, 1}));
}

TEST(KobukiProtocol, UnknownSubPayloadsAreSkippedByLength) {
    const Bytes payload =
        concat({Bytes{200, 3, 0xAA, 0x55, 0x01}, encodeDockingIr({7, 8, 9}), Bytes{99, 0}});
    Feedback fb;
    ASSERT_TRUE(decodeFeedback(payload.data(), payload.size(), fb));
    EXPECT_EQ(fb.unknown_sub_payloads, 2u);
    ASSERT_TRUE(fb.docking_ir);
    EXPECT_EQ(fb.docking_ir->right, 7);
}

TEST(KobukiProtocol, MalformedPayloadsAreRejectedNotCrashed) {
    Feedback fb;
    std::string err;
    const Bytes wrong_len{1, 14, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    EXPECT_FALSE(decodeFeedback(wrong_len.data(), wrong_len.size(), fb, &err));
    EXPECT_NE(err.find("id 1"), std::string::npos) << err;
    const Bytes overrun{4, 7, 1, 2, 3};
    EXPECT_FALSE(decodeFeedback(overrun.data(), overrun.size(), fb, &err));
    const Bytes lone_id{3, 3, 1, 2, 3, 16};
    EXPECT_FALSE(decodeFeedback(lone_id.data(), lone_id.size(), fb, &err));
    EXPECT_TRUE(fb.docking_ir);                           // what decoded before the fault is kept
    const Bytes bad_gyro{13, 8, 0, 4, 1, 2, 3, 4, 5, 6};  // followed_len 4 needs LEN 10
    EXPECT_FALSE(decodeFeedback(bad_gyro.data(), bad_gyro.size(), fb, &err));
    const Bytes good_gyro{13, 8, 0, 3, 1, 2, 3, 4, 5, 6};  // one (x, y, z) sample
    EXPECT_TRUE(decodeFeedback(good_gyro.data(), good_gyro.size(), fb, &err)) << err;
    Commands cmd;
    const Bytes bad_cmd{1, 3, 0, 0, 0};
    EXPECT_FALSE(decodeCommands(bad_cmd.data(), bad_cmd.size(), cmd, &err));
}

TEST(KobukiProtocol, EveryCommandRoundTrips) {
    const Bytes payload =
        concat({encodeBaseControl({-300, -450}), encodeSound({soundNote(440.0), 100}),
                encodeSoundSequence(4), encodeRequestExtra(0x0B), encodeChangeFrame(2),
                encodeRequestEeprom(3), encodeGpOutput(0x00F0),
                encodeSetControllerGain({1, 1, 2, 3}), encodeGetControllerGain()});
    Commands c;
    std::string err;
    ASSERT_TRUE(decodeCommands(payload.data(), payload.size(), c, &err)) << err;
    EXPECT_EQ(*c.base_control, (BaseControl{-300, -450}));
    ASSERT_TRUE(c.sound);
    EXPECT_EQ(c.sound->note, 826);  // 1 / (440 * 2.75e-6)
    EXPECT_EQ(c.sound->duration_ms, 100);
    EXPECT_EQ(*c.sound_sequence, 4);
    EXPECT_EQ(*c.request_extra, 0x0B);
    EXPECT_EQ(*c.change_frame, 2);
    EXPECT_EQ(*c.request_eeprom, 3);
    EXPECT_EQ(*c.gp_output, 0x00F0);
    EXPECT_EQ(c.set_controller_gain->d, 3u);
    EXPECT_TRUE(c.get_controller_gain);
}

TEST(KobukiProtocol, FrameRejectsImpossiblePayloads) {
    EXPECT_THROW(frame(Bytes{1, 0}), rbpf::IoError);
    EXPECT_THROW(frame(Bytes(256, 0)), rbpf::IoError);
    EXPECT_EQ(frame(Bytes(255, 0)).size(), 259u);
    RawGyro too_many;
    too_many.samples.resize(43);
    EXPECT_THROW(encodeRawGyro(too_many), rbpf::IoError);
}

TEST(KobukiProtocol, RandomPayloadsNeverCrashTheDecoders) {
    std::mt19937 rng(42);
    std::uniform_int_distribution<int> byte(0, 255), size(0, 255), small_id(0, 24);
    int accepted = 0;
    for (int round = 0; round < 20000; ++round) {
        Bytes p(size(rng));
        for (std::size_t k = 0; k < p.size(); ++k)
            p[k] = std::uint8_t(k % 7 == 0 ? small_id(rng) : byte(rng));
        Feedback fb;
        Commands cmd;
        accepted += decodeFeedback(p.data(), p.size(), fb) ? 1 : 0;
        decodeCommands(p.data(), p.size(), cmd);
    }
    EXPECT_GT(accepted, 0);  // the empty and some lucky payloads parse
    EXPECT_LT(accepted, 20000);
}
