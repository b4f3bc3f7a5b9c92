#include <rbpf/core/ConfigValue.h>
#include <rbpf/core/Errors.h>
#include <rbpf/core/NumberText.h>
#include <rbpf/live/DeviceClock.h>
#include <rbpf/live/LidarDevice.h>

#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/core/Clock.h>
#include <mrpt/hwdrivers/CHokuyoURG.h>
#include <mrpt/hwdrivers/CLMS100eth.h>
#include <mrpt/hwdrivers/CRoboPeakLidar.h>
#include <mrpt/hwdrivers/CSickLaserSerial.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <sstream>
#include <thread>

namespace rbpf::live {

namespace {
using config::forEachKey;
using config::toInteger;
using config::toReal;

using Clock = std::chrono::steady_clock;
using mrpt::hwdrivers::C2DRangeFinderAbstract;

// "host:port" -> (host, port); port 0 when absent or not a TCP port (1-65535).
std::pair<std::string, unsigned> splitHostPort(const std::string& s) {
    const auto colon = s.rfind(':');
    if (colon == std::string::npos) return {s, 0};
    const auto tcp = parseInteger(s.substr(colon + 1));
    return {s.substr(0, colon), tcp && *tcp >= 1 && *tcp <= 65535 ? unsigned(*tcp) : 0u};
}

bool isNetworkPort(const std::string& port) {
    return !port.empty() && port.front() != '/' && port.find(':') != std::string::npos;
}

}  // namespace

std::string LidarDeviceParams::mrptClass(const std::string& key_path) const {
    if (driver == "hokuyo" || driver == "CHokuyoURG") return "CHokuyoURG";
    if (driver == "sick-serial" || driver == "CSickLaserSerial") return "CSickLaserSerial";
    if (driver == "sick-lms100" || driver == "CLMS100Eth") return "CLMS100Eth";
    if (driver == "rplidar" || driver == "CRoboPeakLidar") return "CRoboPeakLidar";
    throw ConfigError(key_path + ".driver: unknown lidar driver '" + driver +
                      "' (hokuyo, sick-serial, sick-lms100, rplidar)");
}

void LidarDeviceParams::validate(const std::string& key_path) const {
    const std::string cls = mrptClass(key_path);
    const std::string k = key_path + ".";
    if (port.empty()) throw ConfigError(k + "port: empty");
    const bool net = isNetworkPort(port);
    if (cls == "CLMS100Eth" && !net)
        throw ConfigError(k + "port: sick-lms100 needs host:port, got '" + port + "'");
    if ((cls == "CSickLaserSerial" || cls == "CRoboPeakLidar") && net)
        throw ConfigError(k + "port: " + driver + " is a serial device, got '" + port + "'");
    if (net && splitHostPort(port).second == 0)
        throw ConfigError(k + "port: '" + port + "' has no valid TCP port");
    if (baud < 0) throw ConfigError(k + "baud: must be >= 0");
    if (!(lost_timeout_s > 0)) throw ConfigError(k + "lost_timeout_s: must be > 0");
    if (!(open_timeout_s > 0)) throw ConfigError(k + "open_timeout_s: must be > 0");
    if (!(reconnect_period_s > 0)) throw ConfigError(k + "reconnect_period_s: must be > 0");
    if (label.empty()) throw ConfigError(k + "label: empty");
    sickFovDeg(key_path);
}

double LidarDeviceParams::sickFovDeg(const std::string& key_path) const {
    const auto fov = mrpt.find("FOV");
    if (mrptClass(key_path) != "CSickLaserSerial" || fov == mrpt.end()) return 180.0;
    const double deg = toReal(fov->second, key_path + ".mrpt.FOV");
    if (deg != 180.0 && deg != 100.0)
        throw ConfigError(key_path + ".mrpt.FOV: must be 180 or 100 (deg), got '" + fov->second +
                          "'");
    return deg;
}

std::string LidarDeviceParams::toIni() const {
    const std::string cls = mrptClass();
    std::ostringstream ini;
    ini.precision(12);
    ini << "[LIDAR]\n"
        << "sensorLabel = " << label << "\n"
        << "process_rate = 80\n"
        << "pose_x = " << pose.x << "\npose_y = " << pose.y << "\npose_z = " << pose_z << "\n"
        << "pose_yaw = " << pose.theta * 180.0 / M_PI << "\npose_pitch = 0\npose_roll = 0\n";
    const auto [host, tcp] = splitHostPort(port);
    if (cls == "CHokuyoURG") {
        if (isNetworkPort(port))
            ini << "IP_DIR = " << host << "\nPORT_DIR = " << tcp << "\n";
        else
            ini << "COM_port_LIN = " << port << "\n";
        // The sensor's ms counter (after 10 scans MRPT offsets it to the host time of one
        // arrival); LidarDevice maps it to the host clock with the fastest arrival.
        ini << "disable_firmware_timestamp = false\nHOKUYO_motorSpeed_rpm = 0\n";
    } else if (cls == "CLMS100Eth") {
        ini << "ip_address = " << host << "\nTCP_port = " << tcp << "\n";
    } else {
        ini << "COM_port_LIN = " << port << "\n";
        if (cls == "CSickLaserSerial" && baud > 0) ini << "COM_baudRate = " << baud << "\n";
    }
    for (const auto& [key, value] : mrpt) ini << key << " = " << value << "\n";
    return ini.str();
}

LidarDeviceParams LidarDeviceParams::fromYaml(const mrpt::containers::yaml& node,
                                              const std::string& key_path) {
    LidarDeviceParams p;
    const auto mrpt_keys = [&p](const std::string& key, const mrpt::containers::yaml& value,
                                const std::string& where) {
        if (key != "mrpt") return false;
        if (!value.isMap()) throw ConfigError(where + ": must be a mapping of ini keys");
        for (const auto& e : value.asMap()) {
            if (!e.second.isScalar())
                throw ConfigError(where + "." + e.first.as<std::string>() + ": not a scalar");
            p.mrpt[e.first.as<std::string>()] = e.second.as<std::string>();
        }
        return true;
    };
    forEachKey(
        node, key_path,
        [&p](const std::string& key, const std::string& v, const std::string& where) {
            if (key == "driver")
                p.driver = v;
            else if (key == "port")
                p.port = v;
            else if (key == "baud")
                p.baud = static_cast<int>(toInteger(v, where, 0, 10000000));
            else if (key == "pose_x")
                p.pose.x = toReal(v, where);
            else if (key == "pose_y")
                p.pose.y = toReal(v, where);
            else if (key == "pose_z")
                p.pose_z = toReal(v, where);
            else if (key == "pose_yaw_deg")
                p.pose.theta = toReal(v, where) * M_PI / 180.0;
            else if (key == "label")
                p.label = v;
            else if (key == "lost_timeout_s")
                p.lost_timeout_s = toReal(v, where);
            else if (key == "open_timeout_s")
                p.open_timeout_s = toReal(v, where);
            else if (key == "reconnect_period_s")
                p.reconnect_period_s = toReal(v, where);
            else
                throw ConfigError(where + ": unknown key");
        },
        mrpt_keys);
    p.validate(key_path);
    return p;
}

struct LidarDevice::Impl {
    LidarDeviceParams params;
    std::thread thread;
    std::atomic<bool> running{false};
    mutable std::mutex mutex;
    mutable std::condition_variable changed;
    LidarDeviceStatus st;
    std::vector<LidarScan> queue;
    bool outage = false;  ///< the link was lost; the next scan is a reconnection

    void run();
    std::unique_ptr<C2DRangeFinderAbstract> open();
    void setLink(LinkStatus l, const std::string& why = {}) {
        std::lock_guard<std::mutex> lock(mutex);
        if (l == LinkStatus::Lost && !outage) {
            outage = true;
            ++st.lost_count;
        }
        st.link = l;
        if (!why.empty()) st.last_error = why;
        changed.notify_all();
    }
    void pause(double s) {
        const auto end = Clock::now() + std::chrono::duration<double>(s);
        while (running && Clock::now() < end)
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
};

LidarDevice::LidarDevice(LidarDeviceParams params) : impl_(std::make_unique<Impl>()) {
    params.validate();
    impl_->params = std::move(params);
}

LidarDevice::~LidarDevice() { stop(); }

void LidarDevice::start() {
    if (impl_->running.exchange(true)) return;
    impl_->setLink(LinkStatus::Connecting);
    impl_->thread = std::thread([this] { impl_->run(); });
}

void LidarDevice::stop() {
    if (!impl_->running.exchange(false)) return;
    if (impl_->thread.joinable()) impl_->thread.join();
    impl_->setLink(LinkStatus::Stopped);
}

std::vector<LidarScan> LidarDevice::takeScans() {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    std::vector<LidarScan> out;
    out.swap(impl_->queue);
    return out;
}

LidarDeviceStatus LidarDevice::status() const {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->st;
}

bool LidarDevice::waitUntil(const std::function<bool(const LidarDeviceStatus&)>& pred,
                            double timeout_s) const {
    std::unique_lock<std::mutex> lock(impl_->mutex);
    return impl_->changed.wait_for(lock, std::chrono::duration<double>(timeout_s),
                                   [&] { return pred(impl_->st); });
}

std::unique_ptr<C2DRangeFinderAbstract> LidarDevice::Impl::open() {
    const std::string cls = params.mrptClass();
    std::unique_ptr<C2DRangeFinderAbstract> s;
    if (cls == "CHokuyoURG")
        s = std::make_unique<mrpt::hwdrivers::CHokuyoURG>();
    else if (cls == "CLMS100Eth")
        s = std::make_unique<mrpt::hwdrivers::CLMS100Eth>();
    else if (cls == "CSickLaserSerial")
        s = std::make_unique<mrpt::hwdrivers::CSickLaserSerial>();
    else
        s = std::make_unique<mrpt::hwdrivers::CRoboPeakLidar>();
    // MRPT's drivers log to the console; here their errors go to status() instead, and a
    // driver-side reconnect ("connection lost") counts as a loss of the link.
    s->setMinLoggingLevel(mrpt::system::LVL_ERROR);
    s->logging_enable_console_output = false;
    s->logRegisterCallback([this](std::string_view msg, const mrpt::system::VerbosityLevel,
                                  std::string_view, const mrpt::Clock::time_point) {
        std::lock_guard<std::mutex> lock(mutex);
        st.last_error = params.port + ": " + std::string(msg);
        while (!st.last_error.empty() && st.last_error.back() == '\n') st.last_error.pop_back();
        if (msg.find("lost") != std::string_view::npos && !outage) {
            outage = true;
            ++st.lost_count;
            st.link = LinkStatus::Reconnecting;
            changed.notify_all();
        }
    });
    const mrpt::config::CConfigFileMemory ini(params.toIni());
    s->loadConfig(ini, "LIDAR");
    {
        std::lock_guard<std::mutex> lock(mutex);
        ++st.opens;
        st.stamps_settled = false;
    }
    s->initialize();  // throws on a refused connection; a protocol failure sets ssError
    if (s->getState() == mrpt::hwdrivers::CGenericSensor::ssError)
        throw IoError(params.port + ": " + cls + " did not start (no reply or bad reply)");
    return s;
}

void LidarDevice::Impl::run() {
    while (running) {
        std::unique_ptr<C2DRangeFinderAbstract> sensor;
        try {
            sensor = open();
        } catch (const std::exception& e) {
            std::lock_guard<std::mutex> lock(mutex);
            st.last_error = params.port + ": " + e.what();
            st.link = st.scans ? LinkStatus::Reconnecting : LinkStatus::Connecting;
            changed.notify_all();
        }
        if (!sensor) {
            pause(params.reconnect_period_s);
            continue;
        }
        // A fresh driver gets open_timeout_s for its first scan; once streaming, silence longer
        // than lost_timeout_s marks the link lost (the driver may still reconnect by itself,
        // as CHokuyoURG does), and silence beyond lost + open timeouts reopens it here.
        auto last_scan = Clock::now();
        bool streamed = false, reported_lost = false;
        const bool lms100 = params.mrptClass() == "CLMS100Eth";
        // CSickLaserSerial (MRPT 2.5.8) always reports a 180 deg aperture; with FOV = 100 its
        // beams really span 100 deg, so the aperture is set from the configured FOV.
        const bool lms2xx = params.mrptClass() == "CSickLaserSerial";
        const double lms2xx_fov_rad = params.sickFovDeg() * M_PI / 180.0;
        // A new driver has a new time base (CHokuyoURG syncs again, from its 11th scan).
        DeviceClock sensor_clock;
        std::uint64_t scans_here = 0;
        const bool hokuyo = params.mrptClass() == "CHokuyoURG";
        std::string why;
        while (running) {
            mrpt::hwdrivers::CGenericSensor::TListObservations obs;
            const auto call = Clock::now();
            try {
                sensor->doProcess();
                sensor->getObservations(obs);
            } catch (const std::exception& e) {
                why = params.port + ": " + e.what();
                break;
            }
            // CLMS100Eth (MRPT 2.5.8) never notices its socket closing: it decodes its stale
            // receive buffer again, so the last scan repeats at once, forever. A real reply
            // takes >= 40 ms (its read waits out 40 ms of silence), so a faster one is a ghost.
            if (lms100 && !obs.empty() && Clock::now() - call < std::chrono::milliseconds(20)) {
                why = params.port + ": connection closed (the driver repeated its last scan)";
                break;
            }
            bool got = false;
            for (auto& entry : obs) {
                auto scan =
                    std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(entry.second);
                if (!scan) continue;
                // A 0 range is no return (CLMS100Eth keeps it valid: its only test is <= 20 m).
                for (std::size_t i = 0; i < scan->getScanSize(); ++i)
                    if (!(scan->getScanRange(i) > 0.0f)) scan->setScanRangeValidity(i, false);
                if (lms2xx) scan->aperture = static_cast<float>(lms2xx_fov_rad);
                // When the scan was made, on the host clock KobukiDriver stamps odometry with:
                // the driver's stamp (the sensor's clock for CHokuyoURG, its own arrival time
                // for the others) through a DeviceClock.
                const double host = mrpt::Clock::nowDouble();
                const double t = sensor_clock.toHost(scan->timestamp == mrpt::Clock::time_point()
                                                         ? host
                                                         : mrpt::Clock::toDouble(scan->timestamp),
                                                     host);
                scan->timestamp = mrpt::Clock::fromDouble(t);
                std::lock_guard<std::mutex> lock(mutex);
                queue.push_back({t, scan});
                ++st.scans;
                st.stamps_settled = !hokuyo || ++scans_here > 10;
                if (outage) ++st.reconnects;
                outage = false;
                st.link = LinkStatus::Connected;
                changed.notify_all();
                got = streamed = true;
            }
            if (got) {
                reported_lost = false;
                last_scan = Clock::now();
                continue;
            }
            const double silent = std::chrono::duration<double>(Clock::now() - last_scan).count();
            if (streamed && !reported_lost && silent > params.lost_timeout_s) {
                reported_lost = true;
                setLink(LinkStatus::Lost, params.port + ": no scan for " +
                                              std::to_string(params.lost_timeout_s) + " s");
            }
            if (silent > (streamed ? params.lost_timeout_s : 0.0) + params.open_timeout_s) {
                why = params.port + ": no scan for " + std::to_string(silent) + " s";
                break;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        if (!running) break;
        setLink(LinkStatus::Lost, why);
        sensor.reset();
        pause(params.reconnect_period_s);
        if (running) setLink(LinkStatus::Reconnecting);
    }
}

}  // namespace rbpf::live
