#include "mission/http/event_stream.hpp"

#include "mission/lib/state_machine.hpp"
#include "mission/store/proto_json.hpp"

namespace vantage::mission::http {

HttpResponse MissionEventStream(Store& store, const ChangeNotifier& notifier, const std::string& mission_id,
                                std::int64_t after_event_id, EventStreamSettings settings) {
  HttpResponse response;
  response.content_type = "text/event-stream";
  response.headers.emplace_back("Cache-Control", "no-store");
  response.stream = [&store, &notifier, mission_id, after = after_event_id,
                     settings](const ChunkWriter& write) mutable {
    auto last_write = std::chrono::steady_clock::now();
    // Tells the browser how soon to reconnect when the connection drops.
    if (!write("retry: 2000\n\n")) return;
    while (write("")) {  // an empty piece sends nothing; it asks whether the stream is still open
      const std::uint64_t seen = notifier.Version();
      // The state is read before the events: a terminal state's last event is committed with it (as WatchMission).
      const std::optional<v1::Mission> mission = store.GetMission(mission_id);
      const std::vector<v1::MissionEvent> events = store.ListEvents(mission_id, after);
      for (const v1::MissionEvent& event : events) {
        if (!write("id: " + std::to_string(event.event_id()) + "\nevent: " + event.type() + "\ndata: " + ToJson(event) +
                   "\n\n")) {
          return;
        }
        after = event.event_id();
        last_write = std::chrono::steady_clock::now();
      }
      if (!events.empty()) continue;
      if (!mission || IsTerminal(mission->state())) {
        write("event: end\ndata: {}\n\n");
        return;
      }
      notifier.WaitForChange(seen, settings.poll_interval);
      if (std::chrono::steady_clock::now() - last_write >= settings.keepalive_interval) {
        if (!write(": keepalive\n\n")) return;
        last_write = std::chrono::steady_clock::now();
      }
    }
  };
  return response;
}

}  // namespace vantage::mission::http
