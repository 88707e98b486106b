// GET /v1/missions/{id}/thermal: the mission's thermal cloud as binary little-endian PLY, one vertex per point that
// has a temperature, float x y z (mission frame, m) and float temperature (°C).

export interface ThermalCloud {
  count: number;
  positions: Float32Array; // x y z per point
  temperatures: Float32Array; // °C per point
}

export function decodeThermalPly(buffer: ArrayBuffer): ThermalCloud {
  const bytes = new Uint8Array(buffer);
  const marker = "end_header\n";
  const head = new TextDecoder().decode(bytes.subarray(0, Math.min(bytes.length, 4096)));
  const end = head.indexOf(marker);
  if (!head.startsWith("ply\n") || end < 0) throw new Error("the thermal cloud is not a PLY file");
  const header = head.slice(0, end);
  if (!header.includes("format binary_little_endian")) throw new Error("the thermal cloud is not binary little-endian");
  const vertices = /element vertex (\d+)/.exec(header);
  const properties = [...header.matchAll(/property float (\w+)/g)].map((match) => match[1]);
  if (!vertices || properties.join(" ") !== "x y z temperature") {
    throw new Error("the thermal cloud's vertices are not float x y z temperature");
  }
  const count = Number(vertices[1]);
  const offset = new TextEncoder().encode(head.slice(0, end + marker.length)).length;
  if (bytes.length < offset + count * 16) throw new Error("the thermal cloud is truncated");
  const view = new DataView(buffer, offset, count * 16);
  const positions = new Float32Array(count * 3);
  const temperatures = new Float32Array(count);
  for (let i = 0; i < count; i++) {
    positions[3 * i] = view.getFloat32(16 * i, true);
    positions[3 * i + 1] = view.getFloat32(16 * i + 4, true);
    positions[3 * i + 2] = view.getFloat32(16 * i + 8, true);
    temperatures[i] = view.getFloat32(16 * i + 12, true);
  }
  return { count, positions, temperatures };
}
