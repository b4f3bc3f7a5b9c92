#include <rbpf/core/Errors.h>
#include <rbpf/io/OdometryInterpolator.h>
#include <rbpf/io/ScanNormalization.h>
#include <rbpf/live/LiveSource.h>
#include <rbpf/mrpt/Observations.h>

#include <mrpt/core/Clock.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

namespace rbpf::live {

struct LiveSource::Impl {
    KobukiDriver& base;
    LidarDevice& lidar;
    LiveSourceOptions opt;
    std::unique_ptr<io::RawlogWriter> writer;
    io::OdometryInterpolator interpolator;
    std::thread thread;
    std::atomic<bool> stop{false};
    mutable std::mutex mutex;
    std::condition_variable ready;
    std::deque<io::Step> queue;
    bool ended = false;
    std::exception_ptr failure;
    LiveSourceStats st;

    Impl(KobukiDriver& b, LidarDevice& l, LiveSourceOptions o)
        : base(b),
          lidar(l),
          opt(std::move(o)),
          interpolator(io::InputGuard("live", opt.source), opt.max_pending_scans) {}

    void run();
    void drain(bool take_scans = true);
    void release();
};

LiveSource::LiveSource(KobukiDriver& base, LidarDevice& lidar, LiveSourceOptions options)
    : impl_(std::make_unique<Impl>(base, lidar, std::move(options))) {
    if (!impl_->opt.rawlog_path.empty())
        impl_->writer =
            std::make_unique<io::RawlogWriter>(impl_->opt.rawlog_path, impl_->opt.layout);
}

LiveSource::~LiveSource() {
    requestStop();
    if (impl_->thread.joinable()) impl_->thread.join();
}

void LiveSource::start() {
    if (impl_->thread.joinable()) return;
    impl_->thread = std::thread([this] { impl_->run(); });
}

void LiveSource::requestStop() { impl_->stop = true; }
bool LiveSource::stopRequested() const { return impl_->stop; }

std::string LiveSource::name() const {
    return impl_->opt.rawlog_path.empty() ? std::string("live")
                                          : "live (" + impl_->opt.rawlog_path + ")";
}

LiveSourceStats LiveSource::stats() const {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->st;
}

std::optional<io::Step> LiveSource::next() {
    std::unique_lock<std::mutex> lock(impl_->mutex);
    impl_->ready.wait(lock,
                      [&] { return !impl_->queue.empty() || impl_->ended || impl_->failure; });
    if (impl_->failure) std::rethrow_exception(impl_->failure);
    if (impl_->queue.empty()) return std::nullopt;
    io::Step s = std::move(impl_->queue.front());
    impl_->queue.pop_front();
    ++impl_->st.steps_delivered;
    return s;
}

void LiveSource::Impl::drain(bool take_scans) {
    const auto samples = base.takeSamples();
    for (const auto& s : samples) interpolator.addOdometry({s.t, s.pose});
    const auto scans = take_scans ? lidar.takeScans() : std::vector<LidarScan>{};
    for (const auto& sc : scans) {
        io::Step step;
        step.timestamp = sc.t;
        step.scan = io::normalizeObservation(*sc.obs, opt.source);
        step.scan.timestamp = sc.t;
        step.sensor_label = sc.obs->sensorLabel;
        step.observation = std::make_shared<const io::ObjectBytes>(io::objectBytes(*sc.obs));
        interpolator.addScan(std::move(step));
    }
    std::lock_guard<std::mutex> lock(mutex);
    st.odometry_samples += samples.size();
    st.scans_received += scans.size();
}

// Record first, then hand over: the rawlog never lags what the engine has seen.
void LiveSource::Impl::release() {
    while (auto step = interpolator.pop()) {
        if (writer) writer->write(*step);
        const double latency = mrpt::Clock::nowDouble() - step->timestamp;
        std::lock_guard<std::mutex> lock(mutex);
        ++st.steps_produced;
        if (writer) ++st.steps_recorded;
        if (!step->has_odometry) ++st.steps_without_odometry;
        st.last_record_latency_s = latency;
        queue.push_back(std::move(*step));
        ready.notify_all();
    }
}

void LiveSource::Impl::run() {
    try {
        const auto period = std::chrono::duration<double>(opt.poll_period_s);
        while (!stop) {
            drain(true);
            release();
            std::this_thread::sleep_for(period);
        }
        // The last scans still get odometry after their time: a short grace period of
        // odometry only (scans arriving now are after the stop and are not taken).
        drain(true);
        const auto grace_end =
            std::chrono::steady_clock::now() + std::chrono::duration<double>(opt.stop_grace_s);
        while (std::chrono::steady_clock::now() < grace_end) {
            std::this_thread::sleep_for(period);
            drain(false);
            release();
        }
        interpolator.finish();
        release();
        if (writer) writer->close();
    } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        failure = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(mutex);
    ended = true;
    ready.notify_all();
}

}  // namespace rbpf::live
