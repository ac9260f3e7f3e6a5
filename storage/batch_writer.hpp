// The dedicated writer: a thread owning the write connection, one transaction per batch. Implements
// a bounded queue whose enqueue never waits (full: refused, counted), flush(), draining shutdown.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "storage/database.hpp"
#include "storage/record_writer.hpp"
#include "storage/write_op.hpp"

namespace lf::storage {

struct BatchWriterOptions {
  std::size_t queue_capacity = 8192;  // writes waiting at most; more are refused (dropped)
  std::size_t max_batch = 512;        // writes per transaction at most
  // A write waits at most about this long before its batch is committed (unless flushed sooner).
  std::chrono::milliseconds flush_interval{100};
};

struct WriterStats {
  std::uint64_t accepted = 0;  // enqueued
  std::uint64_t dropped = 0;   // refused because the queue was full
  std::uint64_t written = 0;   // committed
  std::uint64_t failed = 0;    // accepted but not written (SQLite refused them; see last_error)
  std::uint64_t batches = 0;   // transactions committed
  std::size_t queued = 0;      // waiting now
  std::size_t max_queued = 0;  // the most ever waiting at once
  std::string last_error{};    // the latest write failure, or empty
};

class BatchWriter {
 public:
  // Takes the (already migrated) write connection; starts the thread.
  BatchWriter(Database db, const BatchWriterOptions& options);
  // Writes everything still queued, then stops the thread.
  ~BatchWriter();
  BatchWriter(const BatchWriter&) = delete;
  BatchWriter& operator=(const BatchWriter&) = delete;

  // Never waits for the disk: queues the write, or returns false (and counts a drop) when full.
  bool enqueue(WriteOp op);
  // Returns once every write accepted before the call is committed (or has failed).
  void flush();
  WriterStats stats() const;

 private:
  void run();
  bool has_work() const;
  std::vector<WriteOp> take_batch();
  // Returns how many of the batch failed; sets failure to why.
  std::size_t write_batch(const std::vector<WriteOp>& batch, std::string& failure);
  std::size_t write_one_by_one(const std::vector<WriteOp>& batch, std::string& failure);

  Database db_;
  RecordWriter records_;
  const BatchWriterOptions options_;

  mutable std::mutex mutex_;
  std::condition_variable work_ready_;
  std::condition_variable work_done_;
  std::deque<WriteOp> queue_;
  std::uint64_t processed_ = 0;     // accepted writes the thread is done with
  std::uint64_t flush_target_ = 0;  // write everything up to this one without waiting
  bool stopping_ = false;
  WriterStats stats_;

  std::thread thread_;  // last: starts once everything above exists
};

}  // namespace lf::storage
