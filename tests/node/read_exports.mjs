// Reads Vantage's survey exports with independent readers and prints what they saw as one JSON document on stdout,
// for tests/unit/mission_export_test.cpp to compare with its input:
//   node read_exports.mjs FILE.las FILE.e57   ->  {"las": {...}, "e57": {...}}
//   node read_exports.mjs --e57-only FILE.e57 ->  {"e57": {...}}  (exit status 1 when the reader refuses the file)
// LAS: @loaders.gl/las (its laz-rs based loader, which reads LAS 1.4's 64-bit point count and point format 6).
// E57: web-e57 (the Rust e57 crate compiled to WebAssembly; it verifies every page's CRC-32C): its JSON conversion
// gives the points of each scan with the scan's pose applied, its XML conversion the XML section it read.
// Node 20 cannot import .wasm modules, so both WebAssembly modules are instantiated here from their bytes.
import {readFileSync} from 'node:fs';
import {createRequire} from 'node:module';
import {dirname, join} from 'node:path';
import {pathToFileURL} from 'node:url';

const require = createRequire(import.meta.url);

function packageRoot(name) {
  // The package's main file sits in dist/ (loaders.gl) or at the top (web-e57); walk up to its package.json.
  let directory = dirname(require.resolve(name));
  while (!directory.endsWith(join('node_modules', ...name.split('/')))) directory = dirname(directory);
  return directory;
}

async function readLas(path) {
  const las = await import('@loaders.gl/las');
  const root = packageRoot('@loaders.gl/las');
  const lazRs = await import(pathToFileURL(join(root, 'dist/libs/laz-rs-wasm/laz_rs_wasm.js')).href);
  lazRs.initSync({module: readFileSync(join(root, 'dist/libs/laz-rs-wasm/laz_rs_wasm_bg.wasm'))});
  const bytes = readFileSync(path);
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  const mesh = await las.LAZRsLoader.parse(buffer, {las: {fp64: true, colorDepth: 16}});
  const header = mesh.loaderData;
  const position = mesh.attributes.POSITION.value;
  const positions = [];
  for (let i = 0; i < position.length; i += 3) positions.push([position[i], position[i + 1], position[i + 2]]);
  return {
    version: header.versionAsString,
    point_format: header.pointsFormatId,
    point_count: header.pointsCount,
    mins: header.mins,
    maxs: header.maxs,
    positions,
    intensities: Array.from(mesh.attributes.intensity.value),
  };
}

async function webE57() {
  const root = packageRoot('web-e57');
  const glue = await import(pathToFileURL(join(root, 'e57_bg.js')).href);
  const {instance} = await WebAssembly.instantiate(readFileSync(join(root, 'e57_bg.wasm')), {'./e57_bg.js': glue});
  glue.__wbg_set_wasm(instance.exports);
  return glue;
}

// The values of one data3D child from the XML section the reader returned.
function scanFromXml(child) {
  const value = (pattern) => {
    const match = child.match(pattern);
    if (!match) throw new Error(`E57 XML: ${pattern} not found`);
    return match[1];
  };
  const number = (structure, tag) =>
    Number(value(new RegExp(`<${structure} type="Structure">.*?<${tag} type="Float">([^<]*)</${tag}>`, 's')));
  const unescape = (text) =>
    text.replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&quot;/g, '"').replace(/&amp;/g, '&');
  return {
    guid: unescape(value(/<guid type="String">([^<]*)<\/guid>/)),
    name: unescape(value(/<name type="String">([^<]*)<\/name>/)),
    record_count: Number(value(/recordCount="(\d+)"/)),
    file_offset: Number(value(/fileOffset="(\d+)"/)),
    rotation: {w: number('rotation', 'w'), x: number('rotation', 'x'), y: number('rotation', 'y'),
               z: number('rotation', 'z')},
    translation: [number('translation', 'x'), number('translation', 'y'), number('translation', 'z')],
  };
}

async function readE57(path) {
  const glue = await webE57();
  const data = new Uint8Array(readFileSync(path));
  const perScan = JSON.parse(glue.convertE57(data, 'JSON'));
  const xml = glue.convertE57(data, 'XML');
  // XYZ lines are "x y z r g b"; without colours the reader writes intensity as grey, 0-255 across intensityLimits.
  const grey = glue.convertE57(data, 'XYZ').split('\n').filter((line) => line.trim() !== '')
                   .map((line) => Number(line.trim().split(/\s+/)[3]));
  const data3D = xml.match(/<data3D [^>]*>(.*)<\/data3D>/s);
  if (!data3D) throw new Error('E57 XML: no data3D');
  const children = data3D[1].split('</vectorChild>').filter((part) => part.includes('<vectorChild'));
  const scans = children.map(scanFromXml);
  scans.forEach((scan, index) => { scan.points_read = perScan[index]?.length ?? 0; });
  return {
    scans,
    points: perScan.flat().map((point) => [point.x, point.y, point.z]),
    intensity_grey: grey,
    declares_temperature: /xmlns:vantage="[^"]+"/.test(xml) && xml.includes('<vantage:temperature '),
  };
}

const args = process.argv.slice(2);
try {
  if (args[0] === '--e57-only' && args.length === 2) {
    process.stdout.write(JSON.stringify({e57: await readE57(args[1])}));
  } else if (args.length === 2) {
    process.stdout.write(JSON.stringify({las: await readLas(args[0]), e57: await readE57(args[1])}));
  } else {
    throw new Error('usage: node read_exports.mjs FILE.las FILE.e57 | --e57-only FILE.e57');
  }
} catch (error) {
  process.stderr.write(`read_exports: ${error?.message ?? error}\n`);
  process.exit(1);
}
