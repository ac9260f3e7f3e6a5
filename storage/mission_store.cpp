#include "storage/mission_store.hpp"

#include <utility>

#include "storage/record_validation.hpp"
#include "storage/schema_migrations.hpp"

namespace lf::storage {
namespace {

Database open_for_writing(const MissionStoreOptions& options) {
  Database db(options.path, {.busy_timeout = options.busy_timeout});
  apply_migrations(db);
  return db;
}

}  // namespace

MissionStore::MissionStore(const MissionStoreOptions& options)
    : path_(options.path),
      writer_(open_for_writing(options), options.writer),
      reader_(options.path, options.busy_timeout, HistoryReader::Mode::beside_writer),
      downsampler_(options.telemetry_period.count()) {}

template <typename Record>
bool MissionStore::save(Record record) {
  validate(record);
  return writer_.enqueue(std::move(record));
}

bool MissionStore::save_goal(GoalRecord goal) {
  return save(std::move(goal));
}
bool MissionStore::save_plan(PlanRecord plan) {
  return save(std::move(plan));
}
bool MissionStore::save_event(EventRecord event) {
  return save(std::move(event));
}
bool MissionStore::save_obstacle(ObstacleRecord obstacle) {
  return save(std::move(obstacle));
}
bool MissionStore::remove_obstacle(ObstacleRemoval removal) {
  return save(std::move(removal));
}

TelemetryOutcome MissionStore::save_telemetry(TelemetryRecord telemetry) {
  validate(telemetry);
  const std::lock_guard lock(telemetry_mutex_);
  if (!downsampler_.due(telemetry.robot, telemetry.time_ms)) {
    ++downsampled_;
    return TelemetryOutcome::downsampled;
  }
  const std::string robot = telemetry.robot;
  const TimeMs time_ms = telemetry.time_ms;
  if (!writer_.enqueue(std::move(telemetry))) return TelemetryOutcome::dropped;
  downsampler_.mark(robot, time_ms);  // a dropped sample leaves the next one due
  return TelemetryOutcome::queued;
}

bool MissionStore::prune_telemetry(TimeMs before_ms) {
  return writer_.enqueue(TelemetryPrune{.before_ms = before_ms});
}

void MissionStore::flush() {
  writer_.flush();
}

WriterStats MissionStore::writer_stats() const {
  return writer_.stats();
}

std::uint64_t MissionStore::telemetry_downsampled() const {
  const std::lock_guard lock(telemetry_mutex_);
  return downsampled_;
}

}  // namespace lf::storage
