// One client's bounded outgoing queue. A slow client never grows server memory and never
// blocks others: past the limits, stale frames of droppable channels (/belief: only the
// newest of each task matters) go first, then the oldest frames of any kind; the caller learns how many
// were dropped so it can tell the client with a status message.
#pragma once
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>

namespace aspectlab::server {

struct OutFrame {
  std::string data;                            // sent first (a whole text frame, or a binary header)
  std::shared_ptr<const std::string> payload;  // then this, shared by every subscriber of a message
  std::size_t size() const { return data.size() + (payload ? payload->size() : 0); }
  bool binary = false;
  bool droppable = false;  // a newer frame of the same channel and stream supersedes it
  std::uint32_t channel = 0;
  std::int64_t stream = 0;  // whose frames they are (a task's): two trials' beliefs never replace each other
};

class SendQueue {
 public:
  SendQueue(std::size_t max_frames, std::size_t max_bytes) : max_frames_(max_frames), max_bytes_(max_bytes) {}

  // Adds a frame; returns how many frames were dropped to make room. The frame at the
  // front may be in flight (being written) and is never dropped.
  std::size_t push(OutFrame f, bool front_in_flight);
  bool empty() const { return q_.empty(); }
  std::size_t size() const { return q_.size(); }
  std::size_t bytes() const { return bytes_; }
  const OutFrame& front() const { return q_.front(); }
  void pop_front();

 private:
  bool over() const { return q_.size() > max_frames_ || bytes_ > max_bytes_; }
  std::deque<OutFrame> q_;
  std::size_t bytes_ = 0;
  std::size_t max_frames_, max_bytes_;
};

inline std::size_t SendQueue::push(OutFrame f, bool front_in_flight) {
  std::size_t dropped = 0;
  const std::size_t first = front_in_flight ? 1 : 0;
  if (f.droppable) {  // a newer frame of this channel makes the queued ones stale
    for (std::size_t i = first; i < q_.size();) {
      if (q_[i].droppable && q_[i].channel == f.channel && q_[i].stream == f.stream) {
        bytes_ -= q_[i].size();
        q_.erase(q_.begin() + std::ptrdiff_t(i));
        ++dropped;
      } else {
        ++i;
      }
    }
  }
  bytes_ += f.size();
  q_.push_back(std::move(f));
  // Still too much: drop droppable frames oldest first, then anything oldest first.
  for (int pass = 0; pass < 2 && over(); ++pass)
    for (std::size_t i = first; i + 1 < q_.size() && over();) {
      if (pass == 1 || q_[i].droppable) {
        bytes_ -= q_[i].size();
        q_.erase(q_.begin() + std::ptrdiff_t(i));
        ++dropped;
      } else {
        ++i;
      }
    }
  return dropped;
}

inline void SendQueue::pop_front() {
  bytes_ -= q_.front().size();
  q_.pop_front();
}

}  // namespace aspectlab::server
