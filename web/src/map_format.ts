// The map's wire format (services/mission/http/map_view.hpp, EncodeMap): a 32-byte little-endian head, then
// float32 x y z per point, then (flag bit 0) float32 intensity per point.

export interface MapCloud {
  positions: Float32Array; // 3 per point, mission frame (z up)
  intensities: Float32Array | null;
  count: number;
  combinedPoints: number; // points in the whole map before decimation
  scans: number;
  voxelM: number;
}

export function decodeMap(buffer: ArrayBuffer): MapCloud {
  if (buffer.byteLength < 32) throw new Error(`map too short (${buffer.byteLength} bytes)`);
  const view = new DataView(buffer);
  const magic = String.fromCharCode(view.getUint8(0), view.getUint8(1), view.getUint8(2), view.getUint8(3));
  if (magic !== "VPC1") throw new Error(`not a Vantage map (magic '${magic}')`);
  const count = view.getUint32(4, true);
  const flags = view.getUint32(8, true);
  const withIntensity = (flags & 1) !== 0;
  const expected = 32 + count * 12 + (withIntensity ? count * 4 : 0);
  if (buffer.byteLength !== expected) throw new Error(`map is ${buffer.byteLength} bytes, expected ${expected}`);
  return {
    positions: new Float32Array(buffer, 32, count * 3),
    intensities: withIntensity ? new Float32Array(buffer, 32 + count * 12, count) : null,
    count,
    combinedPoints: view.getUint32(12, true),
    scans: view.getUint32(16, true),
    voxelM: view.getFloat32(20, true),
  };
}
