// A mission's Server-Sent Events, read with fetch instead of EventSource because EventSource cannot send the
// Authorization header. Reconnects after a drop, resuming after the last event id it saw.

export interface MissionEvent {
  event_id: string;
  type: string;
  state: string;
  json: string;
  created_at: string;
}

export interface StreamHandlers {
  onEvent: (event: MissionEvent) => void;
  onEnd: () => void;
  onStatus: (status: "live" | "reconnecting" | "ended") => void;
}

export function followMission(missionId: string, headers: HeadersInit, handlers: StreamHandlers): () => void {
  const controller = new AbortController();
  let lastEventId = "";
  let ended = false;

  const run = async (): Promise<void> => {
    while (!controller.signal.aborted && !ended) {
      try {
        const query = lastEventId ? `?after=${encodeURIComponent(lastEventId)}` : "";
        const response = await fetch(`/v1/missions/${encodeURIComponent(missionId)}/events${query}`, {
          headers,
          signal: controller.signal,
        });
        if (!response.ok || !response.body) throw new Error(`event stream: HTTP ${response.status}`);
        handlers.onStatus("live");
        const reader = response.body.pipeThrough(new TextDecoderStream()).getReader();
        let pending = "";
        for (;;) {
          const { value, done } = await reader.read();
          if (done) break;
          pending += value;
          let boundary: number;
          while ((boundary = pending.indexOf("\n\n")) >= 0) {
            const block = pending.slice(0, boundary);
            pending = pending.slice(boundary + 2);
            const fields = parseBlock(block);
            if (fields.event === "end") {
              ended = true;
              handlers.onEnd();
            } else if (fields.data !== undefined && fields.event !== undefined) {
              if (fields.id) lastEventId = fields.id;
              handlers.onEvent(JSON.parse(fields.data) as MissionEvent);
            }
          }
        }
      } catch (error) {
        if (controller.signal.aborted) return;
        console.warn("event stream dropped", error);
      }
      handlers.onStatus(ended ? "ended" : "reconnecting");
      if (!ended) await new Promise((resolve) => setTimeout(resolve, 2000));
    }
  };
  void run();
  return () => controller.abort();
}

function parseBlock(block: string): { id?: string; event?: string; data?: string } {
  const fields: { id?: string; event?: string; data?: string } = {};
  for (const line of block.split("\n")) {
    if (line.startsWith(":")) continue; // a comment (keepalive)
    const colon = line.indexOf(":");
    if (colon < 0) continue;
    const name = line.slice(0, colon);
    const value = line.slice(colon + 1).replace(/^ /, "");
    if (name === "id") fields.id = value;
    else if (name === "event") fields.event = value;
    else if (name === "data") fields.data = fields.data === undefined ? value : `${fields.data}\n${value}`;
  }
  return fields;
}
