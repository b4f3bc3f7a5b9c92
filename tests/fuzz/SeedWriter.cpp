// fuzz-seeds DIR: writes the starting inputs of the device and configuration targets into
// DIR/<target>/, made with the project's own encoders so they are well-formed frames for the
// fuzzer to mutate. The log readers' seeds are cut from real logs (run-campaign.sh).
#include <rbpf/core/BinaryStream.h>
#include <rbpf/filter/BasicFilter.h>
#include <rbpf/live/ColaProtocol.h>
#include <rbpf/live/KobukiProtocol.h>
#include <rbpf/live/Lms2xxProtocol.h>
#include <rbpf/run/SessionFile.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace rbpf::live;
namespace filter = rbpf::filter;
namespace io = rbpf::io;
namespace run = rbpf::run;
using rbpf::BinaryWriter;

void write(const fs::path& dir, const std::string& name, const std::string& bytes) {
    fs::create_directories(dir);
    std::ofstream(dir / name, std::ios::binary) << bytes;
}

std::string text(const kobuki::Bytes& b) { return std::string(b.begin(), b.end()); }

kobuki::Bytes concat(std::initializer_list<kobuki::Bytes> parts) {
    kobuki::Bytes out;
    for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: fuzz-seeds DIR\n";
        return 1;
    }
    const fs::path root = argv[1];

    // Kobuki: a feedback frame as the base streams it, a version reply, a command frame.
    kobuki::BasicSensorData basic;
    basic.timestamp_ms = 1234;
    basic.left_encoder = 40000;
    basic.right_encoder = 39990;
    basic.battery_dv = 160;
    kobuki::Inertia inertia;
    inertia.angle_cdeg = 9000;
    const auto feedback =
        kobuki::frame(concat({kobuki::encodeBasicSensorData(basic), kobuki::encodeInertia(inertia),
                              kobuki::encodeCurrent({})}));
    write(root / "kobuki-packets", "feedback", text(feedback));
    write(root / "kobuki-packets", "feedback-twice-garbage-between",
          text(feedback) + "\x12\xAA\x01" + text(feedback));
    write(root / "kobuki-packets", "versions",
          text(kobuki::frame(concat({kobuki::encodeHardwareVersion({1, 0, 4}),
                                     kobuki::encodeFirmwareVersion({1, 2, 0}),
                                     kobuki::encodeUniqueDeviceId({1, 2, 3})}))));
    kobuki::BaseControl drive;
    drive.speed_mm_s = 200;
    drive.radius_mm = 0;
    write(root / "kobuki-packets", "commands",
          text(kobuki::frame(concat({kobuki::encodeBaseControl(drive),
                                     kobuki::encodeRequestExtra(kobuki::kRequestAllVersionInfo),
                                     kobuki::encodeGetControllerGain()}))));
    kobuki::RawGyro gyro;
    gyro.samples = {{1, 2, 3}, {4, 5, 6}};
    write(root / "kobuki-packets", "gyro",
          text(kobuki::frame(concat({kobuki::encodeRawGyro(gyro), kobuki::encodeGpInput({})}))));

    // SCIP: what MRPT's CHokuyoURG sends while opening a URG and streaming from it.
    write(root / "scip-commands", "open", "SCIP2.0\nVV\nPP\nII\nBM\n");
    write(root / "scip-commands", "stream", "MD0044072501000\nQT\n");
    write(root / "scip-commands", "serial", "SS115200\nSCIP2.0\nBM\nME0044072501000\n");
    write(root / "scip-commands", "bad", "MD9999000001000\nMD00440725\nXX\n\n");
    write(root / "scip-commands", "reset", "RS\nHS1\nCR01\nQT\n");

    // SICK CoLa-A: the LMS1xx telegrams MRPT exchanges, and a scan.
    write(root / "sick-cola", "login",
          cola::frame("sMN SetAccessMode 03 F4724744") + cola::frame("sRN LMPscancfg"));
    write(root / "sick-cola", "scancfg",
          cola::frame("sMN mLMPsetscancfg +2500 +1 +2500 -450000 +2250000"));
    write(root / "sick-cola", "subscribe", cola::frame("sEN LMDscandata 1") + cola::frame("sFA 5"));
    cola::ScanTelegram scan;
    scan.ranges_mm = {1000, 1200, 0, 65535, 800};
    scan.config.start_angle = -10000;
    scan.config.stop_angle = 0;
    write(root / "sick-cola", "scan", cola::frame(cola::scanData(scan)));
    scan.type = "sSN";
    write(root / "sick-cola", "scan-twice",
          "\x01junk" + cola::frame(cola::scanData(scan)) + cola::frame(cola::scanData(scan)));

    // SICK LMS2xx: scans in cm and mm mode, an acknowledged command, a corrupted frame.
    lms2xx::ScanData cm;
    cm.ranges = {100, 200, 300, lms2xx::overflowCode(false), 50};
    lms2xx::ScanData mm = cm;
    mm.mm_mode = true;
    mm.ranges = {1000, 2000, lms2xx::overflowCode(true)};
    const auto cm_frame = lms2xx::frame(lms2xx::kSensorAddress, lms2xx::scanPayload(cm));
    const auto mm_frame = lms2xx::frame(lms2xx::kSensorAddress, lms2xx::scanPayload(mm));
    write(root / "sick-lms2xx", "scan-cm", text(cm_frame));
    write(root / "sick-lms2xx", "scan-mm", text(mm_frame));
    write(root / "sick-lms2xx", "ack-and-reply",
          std::string(1, static_cast<char>(lms2xx::kAck)) +
              text(lms2xx::frame(lms2xx::kSensorAddress, {0xA0, 0x00, 0x10})));
    auto corrupt = cm_frame;
    corrupt[6] ^= 0x40;
    write(root / "sick-lms2xx", "bad-crc-then-good", text(corrupt) + text(mm_frame));
    write(root / "sick-lms2xx", "host-command",
          text(lms2xx::frame(lms2xx::kHostAddress, {0x20, 0x24})));

    // Configurations: a map config, a live config, and --set lines.
    write(root / "yaml-config", "map",
          "filter:\n  name: basic\n  particles: 8\n  seed: 3\n  params:\n    resolution: 0.1\n"
          "    threads: 1\nsource:\n  min_range: 0.05\n  max_speed: 3\n  strict: false\n"
          "output:\n  octomap: false\n");
    write(root / "yaml-config", "live-simulated",
          "simulated: true\nduration_s: 5\nfilter:\n  name: annealed-ga\n  particles: 4\n");
    write(root / "yaml-config", "flow", "{filter: {particles: 2, params: {beta: 0.7}}}\n");
    write(root / "yaml-config", "anchors", "base: &b {resolution: 0.05}\nfilter:\n  params: *b\n");
    write(root / "yaml-config", "bad", "filter:\n  particles: [1, 2\n");
    write(root / "set-assignments", "params", "resolution=0.1\nbeta=0.6\nthreads=1\n");
    write(root / "set-assignments", "paths",
          "filter.particles=12\nfilter.seed=7\nsource.max_range=40\n");
    write(root / "set-assignments", "bad", "=3\nresolution\nresolution=abc\nbeta=1e999\n");
    write(root / "set-assignments", "bools", "output.octomap=false\nsource.strict=true\n");
    write(root / "set-assignments", "many",
          "linear_update=0.5\nangular_update=0.25\n"
          "max_map_extent=500\ntemper_cess=0.5\n");

    // A session file (uncompressed: zlib reads such bytes as they are) of a one-particle run
    // of two short scans, and the same compressed.
    {
        filter::EngineConfig config;
        config.particles = 1;
        auto engine = filter::makeBasicEngine(config);
        run::SessionFile session;
        session.rbpf_version = "seed";
        session.filter = "basic";
        session.particles = 1;
        session.seed = config.seed;
        session.config_yaml = "filter:\n  name: basic\n  particles: 1\n";
        session.input = "/logs/tiny.log";
        for (int i = 0; i < 2; ++i) {
            io::Step step;
            step.index = static_cast<std::size_t>(i);
            step.timestamp = i;
            step.odometry = {0.2 * i, 0.0, 0.1 * i};
            step.has_odometry = true;
            step.scan.angle_min = -0.2f;
            step.scan.angle_increment = 0.2f;
            step.scan.max_range = 5.0f;
            step.scan.ranges = {0.5f, 0.6f, 0.5f};
            step.scan.valid = {1, 1, 0};
            session.steps.push_back(engine->process(step));
        }
        BinaryWriter state;
        engine->writeState(state);
        session.engine_state = state.take();
        write(root / "session-file", "one-particle", run::sessionFileBytes(session));
        run::writeSessionFile((root / "session-file" / "one-particle-gz").string(), session);
        session.steps.clear();
        write(root / "session-file", "no-steps", run::sessionFileBytes(session));
    }
    return 0;
}
