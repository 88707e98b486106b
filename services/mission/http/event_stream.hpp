#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "mission/http/http_message.hpp"
#include "mission/lib/change_notifier.hpp"
#include "mission/store/store.hpp"

namespace vantage::mission::http {

struct EventStreamSettings {
  std::chrono::milliseconds poll_interval{500};         // other replicas' changes are seen by polling
  std::chrono::milliseconds keepalive_interval{15000};  // a comment line, so a vanished client is noticed
};

// A mission's events as Server-Sent Events (text/event-stream): "id: <event_id>", "event: <type>", "data: <the
// MissionEvent as JSON>", from the event after `after_event_id` on, woken by the change notifier. Once the mission
// is terminal and every event is sent, an "end" event closes it. A browser resumes with Last-Event-ID.
HttpResponse MissionEventStream(Store& store, const ChangeNotifier& notifier, const std::string& mission_id,
                                std::int64_t after_event_id, EventStreamSettings settings = {});

}  // namespace vantage::mission::http
