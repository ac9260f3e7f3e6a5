#include "storage/batch_writer.hpp"

#include <algorithm>
#include <exception>
#include <iterator>
#include <utility>

#include "storage/storage_error.hpp"
#include "storage/transaction.hpp"

namespace lf::storage {
namespace {

// Failures that belong to one write (a constraint, a value SQLite will not take): worth retrying
// the rest of the batch without it. Anything else (busy, I/O, disk full) fails the whole batch.
bool is_write_specific(const std::exception& error) {
  const auto* storage_error = dynamic_cast<const StorageError*>(&error);
  if (storage_error == nullptr) return true;
  const int primary = storage_error->sqlite_code() & 0xff;
  return primary == SQLITE_CONSTRAINT || primary == SQLITE_MISMATCH || primary == SQLITE_TOOBIG ||
         primary == SQLITE_RANGE;
}

}  // namespace

BatchWriter::BatchWriter(Database db, const BatchWriterOptions& options)
    : db_(std::move(db)),
      records_(db_),
      options_{.queue_capacity = std::max<std::size_t>(options.queue_capacity, 1),
               .max_batch = std::max<std::size_t>(options.max_batch, 1),
               .flush_interval = std::max(options.flush_interval, std::chrono::milliseconds(1))},
      thread_([this] { run(); }) {}

BatchWriter::~BatchWriter() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  work_ready_.notify_one();
  thread_.join();
}

bool BatchWriter::enqueue(WriteOp op) {
  bool batch_full = false;
  {
    const std::lock_guard lock(mutex_);
    if (queue_.size() >= options_.queue_capacity) {
      ++stats_.dropped;
      return false;
    }
    queue_.push_back(std::move(op));
    ++stats_.accepted;
    stats_.max_queued = std::max(stats_.max_queued, queue_.size());
    batch_full = queue_.size() == options_.max_batch;
  }
  if (batch_full) work_ready_.notify_one();
  return true;
}

void BatchWriter::flush() {
  std::unique_lock lock(mutex_);
  const std::uint64_t target = stats_.accepted;
  flush_target_ = std::max(flush_target_, target);
  work_ready_.notify_one();
  work_done_.wait(lock, [&] { return processed_ >= target; });
}

WriterStats BatchWriter::stats() const {
  const std::lock_guard lock(mutex_);
  WriterStats stats = stats_;
  stats.queued = queue_.size();
  return stats;
}

bool BatchWriter::has_work() const {
  return stopping_ || processed_ < flush_target_ || queue_.size() >= options_.max_batch;
}

std::vector<WriteOp> BatchWriter::take_batch() {
  const std::size_t count = std::min(queue_.size(), options_.max_batch);
  std::vector<WriteOp> batch;
  batch.reserve(count);
  const auto end = queue_.begin() + static_cast<std::ptrdiff_t>(count);
  std::move(queue_.begin(), end, std::back_inserter(batch));
  queue_.erase(queue_.begin(), end);
  return batch;
}

void BatchWriter::run() {
  std::unique_lock lock(mutex_);
  while (true) {
    // Woken early by a full batch, a flush or shutdown; otherwise commits what the interval
    // gathered.
    work_ready_.wait_for(lock, options_.flush_interval, [&] { return has_work(); });
    if (queue_.empty()) {
      if (stopping_) return;
      continue;
    }
    const std::vector<WriteOp> batch = take_batch();
    lock.unlock();
    std::string failure;
    const std::size_t failed = write_batch(batch, failure);
    lock.lock();
    processed_ += batch.size();
    stats_.written += batch.size() - failed;
    stats_.failed += failed;
    if (failed < batch.size()) ++stats_.batches;
    if (failed > 0) stats_.last_error = std::move(failure);
    work_done_.notify_all();
  }
}

std::size_t BatchWriter::write_batch(const std::vector<WriteOp>& batch, std::string& failure) {
  try {
    Transaction transaction(db_);
    for (const WriteOp& op : batch) records_.write(op);
    transaction.commit();
    return 0;
  } catch (const std::exception& error) {
    failure = error.what();
    if (batch.size() > 1 && is_write_specific(error)) return write_one_by_one(batch, failure);
    return batch.size();
  }
}

// Rarely needed (records are validated before they are queued): isolates the write SQLite refused
// so that the rest of its batch still reaches the disk.
std::size_t BatchWriter::write_one_by_one(const std::vector<WriteOp>& batch, std::string& failure) {
  std::size_t failed = 0;
  for (const WriteOp& op : batch) {
    try {
      Transaction transaction(db_);
      records_.write(op);
      transaction.commit();
    } catch (const std::exception& error) {
      failure = error.what();
      ++failed;
    }
  }
  return failed;
}

}  // namespace lf::storage
