#include "server/channel_hub.hpp"

#include "server/sim_stream.hpp"
#include "server/wire_json.hpp"

#include <algorithm>
#include <chrono>

namespace aspectlab::server {

using nlohmann::json;

std::uint64_t now_ns() {
  return std::uint64_t(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count());
}

ChannelHub::ChannelHub(const std::vector<ChannelSpec>& specs) {
  std::uint32_t id = 1;
  for (const ChannelSpec& s : specs) {
    Channel c{{id++, s.topic, s.schema_name, s.schema}, s.droppable, std::nullopt, {}};
    infos_.push_back(c.info);
    channels_.push_back(std::move(c));
  }
}

ChannelHub::Channel* ChannelHub::find(std::uint32_t id) {
  for (Channel& c : channels_)
    if (c.info.id == id) return &c;
  return nullptr;
}

void ChannelHub::publish(const std::string& topic, const json& message) {
  // A field with nothing to say is left out: the schemas give each property one type. Copied
  // only when there is one (a camera frame is large and has none).
  const bool has_null =
      message.is_object() && std::any_of(message.begin(), message.end(), [](const json& v) { return v.is_null(); });
  std::shared_ptr<const std::string> payload;
  if (has_null) {
    json sent = message;
    for (auto it = sent.begin(); it != sent.end();) it = it->is_null() ? sent.erase(it) : std::next(it);
    payload = std::make_shared<const std::string>(wire_json(sent));
  } else {
    payload = std::make_shared<const std::string>(wire_json(message));
  }
  const std::uint64_t t = now_ns();
  std::vector<std::pair<std::shared_ptr<WsClient>, std::uint32_t>> targets;
  bool droppable = false;
  std::uint32_t channel_id = 0;
  {
    std::lock_guard lock(mutex_);
    auto it = std::find_if(channels_.begin(), channels_.end(), [&](const Channel& c) { return c.info.topic == topic; });
    if (it == channels_.end()) return;
    it->last = {t, payload};
    droppable = it->droppable;
    channel_id = it->info.id;
    std::erase_if(it->subs, [](const Subscription& s) { return s.client.expired(); });
    for (const Subscription& s : it->subs)
      if (auto c = s.client.lock()) targets.emplace_back(std::move(c), s.id);
  }
  // The task a message belongs to keeps its stale frames apart from another task's.
  const auto task = message.is_object() ? message.find("task_id") : message.end();
  const std::int64_t stream = task != message.end() && task->is_number_integer() ? task->get<std::int64_t>() : 0;
  for (auto& [client, sub] : targets)
    client->deliver({foxglove::message_data_header(sub, t), payload, true, droppable, channel_id, stream});
}

std::optional<std::string> ChannelHub::subscribe(const std::shared_ptr<WsClient>& c, std::uint32_t sub_id,
                                                 std::uint32_t channel_id) {
  std::optional<std::pair<std::uint64_t, std::shared_ptr<const std::string>>> last;
  bool droppable = false;
  {
    std::lock_guard lock(mutex_);
    std::size_t held = 0;
    for (const Channel& ch : channels_)
      for (const Subscription& s : ch.subs) {
        if (s.key != c.get()) continue;
        if (s.id == sub_id) return "subscription id " + std::to_string(sub_id) + " is already in use";
        ++held;
      }
    if (held >= kMaxSubscriptionsPerClient)
      return "a client may hold " + std::to_string(kMaxSubscriptionsPerClient) + " subscriptions; unsubscribe first";
    Channel* ch = find(channel_id);
    if (!ch) return "no channel with id " + std::to_string(channel_id);
    ch->subs.push_back({c, c.get(), sub_id});
    last = ch->last;
    droppable = ch->droppable;
  }
  if (last) c->deliver({foxglove::message_data_header(sub_id, last->first), last->second, true, droppable, channel_id});
  return std::nullopt;
}

void ChannelHub::unsubscribe(const WsClient* c, std::uint32_t sub_id) {
  std::lock_guard lock(mutex_);
  for (Channel& ch : channels_)
    std::erase_if(ch.subs, [&](const Subscription& s) { return s.key == c && s.id == sub_id; });
}

void ChannelHub::remove(const WsClient* c) {
  std::lock_guard lock(mutex_);
  for (Channel& ch : channels_) std::erase_if(ch.subs, [&](const Subscription& s) { return s.key == c; });
}

std::vector<ChannelSpec> lab_channels() {
  const json prob_map = {{"type", "object"}, {"additionalProperties", {{"type", "number"}}}};
  // Every property one type, as Foxglove Studio's and Lichtblick's schema parsers require: a
  // field with nothing to say is left out of the message (publish drops top-level nulls).
  const json ids = {{"task_id", {{"type", "integer"}}}, {"trial_id", {{"type", "integer"}}}};
  json belief_props = ids;
  belief_props["step"] = {{"type", "integer"}};
  belief_props["objects"] = prob_map;
  belief_props["aspects"] = prob_map;
  belief_props["entropy"] = {
      {"type", "object"},
      {"properties", {{"object_bits", {{"type", "number"}}}, {"state_bits", {{"type", "number"}}}}}};
  json trace_props = ids;
  trace_props["scenario"] = {{"type", "string"}};
  // A step of the trace; the closing message has no step but the result.
  trace_props["step"] = {{"type", "object"},
                         {"required", {"index", "action", "scores", "observation", "belief", "entropy"}}};
  trace_props["result"] = {{"type", "object"}};
  return {
      {"/task/status",
       "aspectlab.TaskStatus",
       {{"type", "object"},
        {"required", {"id", "kind", "status"}},
        {"properties",
         {{"id", {{"type", "integer"}}},
          {"kind", {{"type", "string"}}},
          {"status", {{"type", "string"}, {"enum", {"QUEUED", "RUNNING", "SUCCEEDED", "FAILED", "CANCELLED"}}}},
          {"trial_id", {{"type", "integer"}}},
          {"progress", {{"type", "object"}}}}}},
       false},
      {"/belief",
       "aspectlab.Belief",
       {{"type", "object"},
        {"required", {"task_id", "step", "objects", "aspects", "entropy"}},
        {"properties", belief_props}},
       true},
      {"/plan/trace",
       "aspectlab.PlanTraceStep",
       {{"type", "object"}, {"required", {"task_id"}}, {"properties", trace_props}},
       false},
      {"/log",
       "aspectlab.Log",
       {{"type", "object"},
        {"required", {"level", "message"}},
        {"properties",
         {{"level", {{"type", "string"}, {"enum", {"debug", "info", "warning", "error"}}}},
          {"message", {{"type", "string"}}}}}},
       false},
      // The model's ATG (one graph per object, Ch. 3) with, each step, the belief's mass on every
      // aspect, the action that led there and the aspects it was expected to lead to (Eq. 4.1):
      // what the dashboard draws, for any client. Each message is whole, so only the newest matters.
      {"/atg",
       "aspectlab.AtgState",
       {{"type", "object"},
        {"required", {"task_id", "step", "graphs", "aspects"}},
        {"properties",
         {{"task_id", {{"type", "integer"}}},
          {"trial_id", {{"type", "integer"}}},
          {"model", {{"type", "string"}}},
          {"step", {{"type", "integer"}}},
          {"graphs", {{"type", "array"}, {"items", {{"type", "object"}}}}},
          {"aspects", prob_map},
          {"action", {{"type", "string"}}},
          {"expected", prob_map}}}},
       true},
      {"/camera", "foxglove.CompressedImage", compressed_image_schema(), true},
      {"/scene", "foxglove.SceneUpdate", scene_update_schema(), true},
  };
}

}  // namespace aspectlab::server
