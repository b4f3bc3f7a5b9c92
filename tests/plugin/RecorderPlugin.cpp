// Test plugin "recorder": an engine that only records the Steps it saw, with two parameters.
// Exports one extra C symbol so tests can check that destroy ran inside the plugin.

#include <rbpf/plugin/PluginApi.h>

#include <atomic>
#include <memory>
#include <stdexcept>

namespace {

std::atomic<int> live_engines{0};

class RecorderEngine : public rbpf::filter::Engine {
   public:
    explicit RecorderEngine(const rbpf::filter::EngineConfig& config)
        : particles_(config.particles), gain_(config.params.getDouble("gain")) {
        ++live_engines;
    }
    ~RecorderEngine() override { --live_engines; }

    rbpf::filter::StepStats process(const rbpf::io::Step& step) override {
        snapshot_.step += 1;
        snapshot_.timestamp = step.timestamp;
        snapshot_.odometry.push_back({step.timestamp, step.odometry});
        snapshot_.best_path.push_back({step.timestamp, step.odometry});
        rbpf::filter::StepStats s;
        s.index = step.index;
        s.timestamp = step.timestamp;
        s.particles = particles_;
        s.set("gain", gain_, rbpf::filter::Diagnostic::Kind::Mean);  // a figure of its own
        s.best_pose = step.odometry;
        return s;
    }

    std::shared_ptr<const rbpf::filter::Snapshot> snapshot() const override {
        return std::make_shared<const rbpf::filter::Snapshot>(snapshot_);
    }

   private:
    std::size_t particles_;
    double gain_;
    rbpf::filter::Snapshot snapshot_;
};

std::vector<rbpf::ParamSpec> recorderParams() {
    rbpf::ParamSpec gain;
    gain.name = "gain";
    gain.type = rbpf::ParamSpec::Type::Double;
    gain.default_value = 0.5;
    gain.min = 0.0;
    gain.max = 1.0;
    gain.description = "reported back as the diagnostic \"gain\" of every step";
    rbpf::ParamSpec fail;
    fail.name = "fail_create";
    fail.type = rbpf::ParamSpec::Type::Bool;
    fail.default_value = false;
    fail.description = "when true, creating the engine fails";
    return {gain, fail};
}

std::unique_ptr<RecorderEngine> makeRecorder(const rbpf::filter::EngineConfig& config) {
    if (config.params.getBool("fail_create"))
        throw std::runtime_error("recorder asked to fail (fail_create=true)");
    return std::make_unique<RecorderEngine>(config);
}

}  // namespace

RBPF_DECLARE_PLUGIN("recorder", "Records the steps it sees (test plugin)", recorderParams,
                    makeRecorder)

extern "C" RBPF_PLUGIN_EXPORT int rbpf_test_recorder_live_engines() { return live_engines; }
