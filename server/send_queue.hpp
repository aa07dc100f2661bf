// One client's bounded outgoing queue. A client that keeps up gets every frame. A slow client
// never grows server memory and never blocks others: only past the limits (real backpressure),
// stale frames of droppable channels (/belief, /atg: a newer frame of the same task supersedes
// them) go first, then other droppable frames, then the oldest of any kind; the caller learns
// how many were dropped so it can tell the client with a status message.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <utility>
#include <vector>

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
  bytes_ += f.size();
  q_.push_back(std::move(f));
  if (!over()) return 0;  // a client that keeps up loses nothing, stale or not
  const std::size_t first = front_in_flight ? 1 : 0;
  // Which queued frames a newer frame of the same channel and stream supersedes.
  std::vector<bool> stale(q_.size(), false);
  std::vector<std::pair<std::uint32_t, std::int64_t>> newest_seen;
  for (std::size_t i = q_.size(); i-- > first;) {
    if (!q_[i].droppable) continue;
    const std::pair key{q_[i].channel, q_[i].stream};
    if (std::find(newest_seen.begin(), newest_seen.end(), key) != newest_seen.end())
      stale[i] = true;
    else
      newest_seen.push_back(key);
  }
  // Backpressure: stale frames go first, then droppable ones, then anything, oldest first.
  // The frame just pushed stays.
  std::size_t dropped = 0;
  for (int pass = 0; pass < 3 && over(); ++pass)
    for (std::size_t i = first; i + 1 < q_.size() && over();) {
      const bool drop = pass == 2 || (pass == 1 && q_[i].droppable) || (pass == 0 && stale[i]);
      if (drop) {
        bytes_ -= q_[i].size();
        q_.erase(q_.begin() + std::ptrdiff_t(i));
        stale.erase(stale.begin() + std::ptrdiff_t(i));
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
