// Colour ramps for the point cloud: by height (floor blue → ceiling red), by intensity (grey scale, stretched
// between the 2nd and 98th percentile so a few bright returns do not wash out the rest) or by temperature (the
// thermal cloud, cold blue → warm red over its 2nd to 98th percentile, the range the legend shows).

function ramp(t: number, out: Float32Array, offset: number): void {
  // A perceptually even-ish blue → cyan → green → yellow → red ramp.
  const stops = [
    [0.19, 0.07, 0.98],
    [0.1, 0.7, 0.95],
    [0.25, 0.85, 0.35],
    [0.98, 0.85, 0.15],
    [0.9, 0.15, 0.1],
  ];
  const x = Math.min(Math.max(t, 0), 1) * (stops.length - 1);
  const i = Math.min(Math.floor(x), stops.length - 2);
  const f = x - i;
  for (let c = 0; c < 3; c++) out[offset + c] = stops[i][c] * (1 - f) + stops[i + 1][c] * f;
}

function percentile(values: Float32Array, stride: number, offset: number, q: number): number {
  const sample: number[] = [];
  const step = Math.max(1, Math.floor(values.length / stride / 20000));
  for (let i = offset; i < values.length; i += stride * step) sample.push(values[i]);
  if (sample.length === 0) return 0;
  sample.sort((a, b) => a - b);
  return sample[Math.min(sample.length - 1, Math.floor(q * sample.length))];
}

export function colourByHeight(positions: Float32Array, count: number): Float32Array {
  const colours = new Float32Array(count * 3);
  const low = percentile(positions, 3, 2, 0.01);
  const high = percentile(positions, 3, 2, 0.99);
  const span = Math.max(high - low, 1e-3);
  for (let i = 0; i < count; i++) ramp((positions[3 * i + 2] - low) / span, colours, 3 * i);
  return colours;
}

export function colourByIntensity(intensities: Float32Array, count: number): Float32Array {
  const colours = new Float32Array(count * 3);
  const low = percentile(intensities, 1, 0, 0.02);
  const high = percentile(intensities, 1, 0, 0.98);
  const span = Math.max(high - low, 1e-6);
  for (let i = 0; i < count; i++) {
    const v = 0.15 + 0.85 * Math.min(Math.max((intensities[i] - low) / span, 0), 1);
    colours[3 * i] = colours[3 * i + 1] = colours[3 * i + 2] = v;
  }
  return colours;
}

export interface TemperatureScale {
  minC: number;
  maxC: number;
}

// The thermal cloud's colour scale: its 2nd and 98th percentile, at least 1 K apart.
export function temperatureScale(temperatures: Float32Array): TemperatureScale {
  const low = percentile(temperatures, 1, 0, 0.02);
  const high = percentile(temperatures, 1, 0, 0.98);
  const middle = 0.5 * (low + high);
  return high - low >= 1 ? { minC: low, maxC: high } : { minC: middle - 0.5, maxC: middle + 0.5 };
}

export function colourByTemperature(temperatures: Float32Array, count: number, scale: TemperatureScale): Float32Array {
  const colours = new Float32Array(count * 3);
  const span = scale.maxC - scale.minC;
  for (let i = 0; i < count; i++) ramp((temperatures[i] - scale.minC) / span, colours, 3 * i);
  return colours;
}

// The same ramp as a CSS gradient, bottom (cold) to top (warm), for the legend.
export function temperatureGradientCss(): string {
  const stops: string[] = [];
  const rgb = new Float32Array(3);
  for (let k = 0; k <= 8; k++) {
    ramp(k / 8, rgb, 0);
    stops.push(`rgb(${Math.round(rgb[0] * 255)}, ${Math.round(rgb[1] * 255)}, ${Math.round(rgb[2] * 255)}) ${k * 12.5}%`);
  }
  return `linear-gradient(to top, ${stops.join(", ")})`;
}
