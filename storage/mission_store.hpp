// The fleet server's storage facade: validated writes through the batch writer, telemetry
// downsampling, and reads (history, restore) on a connection of their own.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <span>

#include "storage/batch_writer.hpp"
#include "storage/database.hpp"
#include "storage/history_queries.hpp"
#include "storage/history_reader.hpp"
#include "storage/records.hpp"
#include "storage/restore.hpp"
#include "storage/telemetry_downsampler.hpp"

namespace lf::storage {

struct MissionStoreOptions {
  std::filesystem::path path{};  // the database file (with -wal and -shm next to it)
  BatchWriterOptions writer{};
  // Telemetry history keeps at most one sample per robot per period (0: every sample).
  std::chrono::milliseconds telemetry_period{1000};
  std::chrono::milliseconds busy_timeout{5000};
};

enum class TelemetryOutcome {
  queued,
  downsampled,  // within a period of the robot's last kept sample: not stored, by design
  dropped,      // the writer's queue was full: counted in WriterStats::dropped
};

class MissionStore {
 public:
  // Opens or creates the file and migrates it (see schema_migrations.hpp). Throws NotADatabase,
  // SchemaTooNew or StorageError, each naming the file.
  explicit MissionStore(const MissionStoreOptions& options);
  // Writes everything still queued before returning.
  ~MissionStore() = default;
  MissionStore(const MissionStore&) = delete;
  MissionStore& operator=(const MissionStore&) = delete;

  // Writes. Each validates the record first (InvalidRecord names the field), never waits for the
  // disk, and returns false when the writer's queue is full (the drop is counted). Thread-safe.
  bool save_goal(GoalRecord goal);  // also appends a transition when its state changed
  bool save_plan(PlanRecord plan);
  bool save_event(EventRecord event);
  bool save_obstacle(ObstacleRecord obstacle);  // upsert by id
  bool remove_obstacle(ObstacleRemoval removal);
  TelemetryOutcome save_telemetry(TelemetryRecord telemetry);
  bool prune_telemetry(TimeMs before_ms);  // retention: drop telemetry older than before_ms

  // Returns once everything accepted so far is committed (or has failed: see writer_stats()).
  void flush();
  WriterStats writer_stats() const;
  std::uint64_t telemetry_downsampled() const;

  // Reads see what the writer has committed (not what is still queued). Thread-safe.
  HistoryReader& history() { return reader_; }
  RestoredState restore(TimeMs now_ms) { return reader_.restore(now_ms); }
  Page<GoalRecord> goals(const HistoryFilter& filter, std::span<const GoalState> states = {}) {
    return reader_.goals(filter, states);
  }
  Page<GoalTransition> goal_transitions(const HistoryFilter& filter,
                                        std::span<const GoalState> to_states = {}) {
    return reader_.goal_transitions(filter, to_states);
  }
  Page<PlanRecord> plans(const HistoryFilter& filter) { return reader_.plans(filter); }
  Page<EventRecord> events(const HistoryFilter& filter, std::span<const EventKind> kinds = {}) {
    return reader_.events(filter, kinds);
  }
  Page<TelemetryRecord> telemetry(const HistoryFilter& filter) { return reader_.telemetry(filter); }

  const std::filesystem::path& path() const { return path_; }

 private:
  template <typename Record>
  bool save(Record record);

  std::filesystem::path path_;
  BatchWriter writer_;  // before reader_: its connection migrates the file first
  HistoryReader reader_;
  mutable std::mutex telemetry_mutex_;
  TelemetryDownsampler downsampler_;
  std::uint64_t downsampled_ = 0;
};

}  // namespace lf::storage
