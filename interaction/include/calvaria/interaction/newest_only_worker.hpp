#pragma once
// A background thread that makes one result per request, and only for the newest request: requests
// that come faster than results are made are dropped but for the last, so that dragging a marker or
// a slider never waits for a design. Shared by the implant and the plate previews.

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

namespace calvaria::interaction {

// Result has a member `std::uint64_t request`: the worker sets it to the number of the request it answers.
template <typename Request, typename Result>
class NewestOnlyWorker {
 public:
  // `make` runs on the worker thread, one request at a time; whatever it keeps between requests is
  // its own (no lock guards it).
  explicit NewestOnlyWorker(std::function<Result(const Request&)> make) : make_(std::move(make)), thread_([this] { work(); }) {}
  ~NewestOnlyWorker() {  // finishes the result under way, drops the rest
    {
      const std::lock_guard lock(mutex_);
      stopping_ = true;
      pending_.reset();
    }
    changed_.notify_all();
    thread_.join();
  }
  NewestOnlyWorker(const NewestOnlyWorker&) = delete;
  NewestOnlyWorker& operator=(const NewestOnlyWorker&) = delete;

  // Asks for a result; returns the request's number (from 1).
  std::uint64_t request(Request asked) {
    std::uint64_t number = 0;
    {
      const std::lock_guard lock(mutex_);
      number = ++requested_;
      pending_.emplace(number, std::move(asked));
    }
    changed_.notify_all();
    return number;
  }
  // The newest result finished since the last take(); nullopt when none.
  std::optional<Result> take() {
    const std::lock_guard lock(mutex_);
    return std::exchange(finished_, std::nullopt);
  }
  // Blocks until request `number` (or a later one) is finished, and takes its result.
  Result waitFor(std::uint64_t number) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return finished_ && finished_->request >= number; });
    return std::move(*std::exchange(finished_, std::nullopt));
  }
  bool busy() const {
    const std::lock_guard lock(mutex_);
    return working_ || pending_.has_value();
  }

 private:
  void work() {
    for (;;) {
      std::pair<std::uint64_t, Request> next;
      {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [&] { return stopping_ || pending_.has_value(); });
        if (stopping_) return;
        next = std::move(*pending_);
        pending_.reset();
        working_ = true;
      }
      Result made = make_(next.second);
      made.request = next.first;
      {
        const std::lock_guard lock(mutex_);
        finished_ = std::move(made);
        working_ = false;
      }
      changed_.notify_all();
    }
  }

  std::function<Result(const Request&)> make_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<std::pair<std::uint64_t, Request>> pending_;
  std::optional<Result> finished_;
  std::uint64_t requested_ = 0;
  bool working_ = false, stopping_ = false;
  std::thread thread_;  // last: started once everything it uses is made, joined before it goes
};

}  // namespace calvaria::interaction
