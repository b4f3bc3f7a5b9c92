#include <rbpf/filter/Particle.h>

#include <algorithm>

namespace rbpf::filter {

PathNode::PathNode(const TimedPose& pose, std::shared_ptr<const PathNode> parent)
    : pose_(pose), parent_(std::move(parent)), length_(parent_ ? parent_->length_ + 1 : 1) {}

PathNode::~PathNode() {
    // Unlink the chain while we are the last owner of each next node, so destroying a path of
    // many thousand poses does not recurse once per node.
    std::shared_ptr<const PathNode> next = std::move(parent_);
    while (next && next.use_count() == 1) next = std::move(next->parent_);
}

std::vector<TimedPose> PathNode::toVector(const std::shared_ptr<const PathNode>& tail) {
    std::vector<TimedPose> out;
    out.reserve(tail ? tail->length() : 0);
    for (const PathNode* n = tail.get(); n; n = n->parent_.get()) out.push_back(n->pose_);
    std::reverse(out.begin(), out.end());
    return out;
}

}  // namespace rbpf::filter
