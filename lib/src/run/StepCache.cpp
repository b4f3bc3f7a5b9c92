#include <rbpf/run/StepCache.h>

#include <limits>
#include <utility>

namespace rbpf::run {

StepCache::StepCache(std::unique_ptr<io::Source> source) : source_(std::move(source)) {}

void StepCache::readUpTo(std::size_t index) {
    while (steps_.size() <= index && !ended_) {
        std::optional<io::Step> s;
        try {
            s = source_->next();
        } catch (...) {
            ended_ = true;  // the source is not read again past an error: the Steps before it stay
            throw;
        }
        if (!s) {
            ended_ = true;
            break;
        }
        steps_.push_back(std::move(*s));
    }
}

std::optional<io::Step> StepCache::at(std::size_t index) {
    std::lock_guard<std::mutex> lock(mutex_);
    readUpTo(index);
    if (index < steps_.size()) return steps_[index];
    return std::nullopt;
}

std::size_t StepCache::readAll() {
    std::lock_guard<std::mutex> lock(mutex_);
    readUpTo(std::numeric_limits<std::size_t>::max());
    return steps_.size();
}

std::size_t StepCache::cached() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return steps_.size();
}

double StepCache::progress() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return source_->progress();
}

std::string StepCache::name() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return source_->name();
}

std::optional<io::Step> CachedSource::next() {
    std::optional<io::Step> s = cache_->at(cursor_);
    if (s) ++cursor_;
    return s;
}

}  // namespace rbpf::run
