#include "fleet_api/matching.hpp"

#include "fleet_api/dds_error.hpp"
#include "fleet_api/wait_set.hpp"

namespace lf::dds {
namespace {

using Clock = std::chrono::steady_clock;

std::size_t matched_readers(dds_entity_t writer) {
  dds_publication_matched_status_t status;
  check(dds_get_publication_matched_status(writer, &status), "get publication matched status");
  return status.current_count;
}

std::size_t matched_writers(dds_entity_t reader) {
  dds_subscription_matched_status_t status;
  check(dds_get_subscription_matched_status(reader, &status), "get subscription matched status");
  return status.current_count;
}

// Getting the matched status resets its trigger, so the waitset only wakes on a new change.
template <class CountMatches>
bool wait_for_matches(dds_entity_t endpoint, std::size_t count, std::chrono::nanoseconds timeout,
                      CountMatches count_matches) {
  WaitSet waitset(checked_entity(dds_get_participant(endpoint), "get participant"));
  waitset.attach(endpoint);
  const auto deadline = Clock::now() + timeout;
  while (count_matches(endpoint) < count) {
    const auto left = deadline - Clock::now();
    if (left <= Clock::duration::zero()) return false;
    waitset.wait(left);
  }
  return true;
}

}  // namespace

bool wait_for_readers(dds_entity_t writer, std::size_t count, std::chrono::nanoseconds timeout) {
  return wait_for_matches(writer, count, timeout, matched_readers);
}

bool wait_for_writers(dds_entity_t reader, std::size_t count, std::chrono::nanoseconds timeout) {
  return wait_for_matches(reader, count, timeout, matched_writers);
}

bool wait_for_acknowledgements(dds_entity_t writer, std::chrono::nanoseconds timeout) {
  const dds_return_t result = dds_wait_for_acks(writer, timeout.count());
  if (result == DDS_RETCODE_TIMEOUT) return false;
  check(result, "wait for acknowledgements");
  return true;
}

}  // namespace lf::dds
