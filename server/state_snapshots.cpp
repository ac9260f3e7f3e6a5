#include "server/state_snapshots.hpp"

namespace lf::server {

std::shared_ptr<const std::string> StateSnapshots::current(
    const std::function<std::string()>& build) {
  const std::lock_guard lock(mutex_);
  const auto now = Clock::now();
  if (!snapshot_ || now - built_ >= max_age_) {
    snapshot_ = std::make_shared<const std::string>(build());
    built_ = now;
  }
  return snapshot_;
}

void StateSnapshots::invalidate() {
  const std::lock_guard lock(mutex_);
  snapshot_.reset();
}

}  // namespace lf::server
