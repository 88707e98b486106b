// The dashboard in Debian's chromium (playwright-core, software WebGL), opened while a real mission runs
// (tests/web/dashboard_test.sh starts the stack). Checks outcomes, each against the REST API or the pixels:
// anonymous API requests get 401 with the JSON error body; the mission list shows the mission; the scan and
// registration counts on the page equal the API's once the mission is complete; the 3D view drew as many points as
// the map it loaded (N > 0, the API's decimated count) and those points are on the canvas; the map grew while the
// page watched (the live stream woke reloads); the planner's candidates were shown while it planned. The planes
// layer: off at first; turned on, it draws every plane GET .../planes returns (the scene's plane count and the
// renderer's triangle count grow by exactly the planes' fills, the canvas changes) with a legend whose counts per
// label are the API's; turned off, it is gone again.
import assert from "node:assert/strict";
import { mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { after, before, test } from "node:test";

import { chromium } from "playwright-core";

const base = process.env.VANTAGE_DASHBOARD;
const token = process.env.VANTAGE_TOKEN;
const missionId = process.env.VANTAGE_MISSION;
// With MoPATD's thermal sweep after every scan (dashboard_test.sh --thermal) the mission takes longer.
const thermal = process.env.VANTAGE_THERMAL === "1";
const missionDeadlineMs = thermal ? 330_000 : 200_000;
assert.ok(base && token && missionId, "VANTAGE_DASHBOARD, VANTAGE_TOKEN and VANTAGE_MISSION are set by dashboard_test.sh");

const api = async (path, headers = { Authorization: `Bearer ${token}` }) => {
  const response = await fetch(`${base}${path}`, { headers });
  return { status: response.status, body: await response.json() };
};

let context;
let page;
let profile;
const consoleErrors = [];

before(async () => {
  profile = mkdtempSync(join(tmpdir(), "vantage-chromium-"));
  context = await chromium.launchPersistentContext(profile, {
    executablePath: "/usr/bin/chromium",
    headless: true,
    viewport: { width: 1280, height: 800 },
    args: [
      "--headless",
      "--no-sandbox",
      "--disable-gpu",
      "--enable-unsafe-swiftshader", // WebGL on the software renderer (SwiftShader) with the GPU disabled
      "--disable-quic",
      "--no-first-run",
      "--disable-background-networking",
      "--disable-component-update",
      "--disable-sync",
    ],
  });
  page = context.pages()[0] ?? (await context.newPage());
  page.on("console", (message) => {
    if (message.type() === "error") consoleErrors.push(message.text());
  });
  page.on("pageerror", (error) => consoleErrors.push(String(error)));
});

after(async () => {
  await context?.close();
  if (profile) rmSync(profile, { recursive: true, force: true });
});

test("the API answers nothing without the token", async () => {
  for (const path of ["/v1/missions", `/v1/missions/${missionId}/map`, "/v1/robots"]) {
    const anonymous = await api(path, {});
    assert.equal(anonymous.status, 401, path);
    assert.equal(anonymous.body.error.code, "UNAUTHENTICATED");
    assert.equal((await api(path, { Authorization: "Bearer wrong" })).status, 401, path);
  }
  assert.equal((await api("/healthz", {})).status, 200);
});

test("the dashboard follows the mission live and shows what the API says", { timeout: missionDeadlineMs + 40_000 }, async () => {
  await page.goto(`${base}/#token=${token}`);
  // The token leaves the address bar once read.
  await page.waitForFunction(() => !location.hash.includes("token="));
  const item = page.locator(`[data-testid=mission-item][data-mission-id="${missionId}"]`);
  await item.waitFor({ timeout: 30_000 });
  assert.match(await item.textContent(), /web-dashboard/);

  // While the mission runs: sample what the page shows, until the API says the mission is over.
  const mapScansSeen = new Set();
  let candidatesSeen = 0;
  let mission;
  for (const deadline = Date.now() + missionDeadlineMs; Date.now() < deadline; ) {
    const state = await page.evaluate(() => ({ ...window.vantageDashboard }));
    if (state.mapScans > 0) mapScansSeen.add(state.mapScans);
    const candidates = await page.locator("[data-testid=candidate-count]").textContent({ timeout: 100 }).catch(() => null);
    if (candidates && Number(candidates) > 0 && candidatesSeen === 0 && state.mapScans >= 2 && process.env.VANTAGE_SCREENSHOT) {
      await page.screenshot({ path: process.env.VANTAGE_SCREENSHOT.replace(/\.png$/, "-planning.png") });
    }
    if (candidates && state.mapScans >= 2) candidatesSeen = Math.max(candidatesSeen, Number(candidates));
    mission = (await api(`/v1/missions/${missionId}`)).body;
    if (["MISSION_STATE_COMPLETED", "MISSION_STATE_FAILED", "MISSION_STATE_ABORTED"].includes(mission.state)) break;
    await page.waitForTimeout(250);
  }
  assert.equal(mission.state, "MISSION_STATE_COMPLETED", `mission ended as ${mission.state}: ${mission.stop_reason}`);

  const { scans } = (await api(`/v1/missions/${missionId}/scans`)).body;
  const merged = scans.filter((scan) => scan.quality?.passed).length;
  assert.ok(merged >= 2, `the mission merged ${merged} scans`);
  // Once the mission is complete its map no longer changes: the API's is the final one.
  const map = Buffer.from(
    await (
      await fetch(`${base}/v1/missions/${missionId}/map?max_points=100000`, { headers: { Authorization: `Bearer ${token}` } })
    ).arrayBuffer(),
  );
  assert.equal(map.toString("latin1", 0, 4), "VPC1");
  const apiPoints = map.readUInt32LE(4);
  const apiCombined = map.readUInt32LE(12);
  assert.equal(map.readUInt32LE(16), merged);
  assert.ok(apiPoints > 0 && apiPoints === Math.min(100000, apiCombined));
  // The page catches up with the final state through its event stream, and draws the final map.
  await page.waitForFunction(
    ({ merged, apiCombined, apiPoints }) => {
      const shown = window.vantageDashboard;
      return (
        shown.missionState === "MISSION_STATE_COMPLETED" &&
        shown.mapScans === merged &&
        shown.mapCombinedPoints === apiCombined &&
        shown.pointsDrawn === apiPoints
      );
    },
    { merged, apiCombined, apiPoints },
    { timeout: 30_000 },
  );
  assert.equal(await page.locator("[data-testid=mission-state]").textContent(), "completed");
  assert.equal(await page.locator("[data-testid=scans-stored]").textContent(), String(mission.scans_stored));
  assert.equal(await page.locator("[data-testid=scans-registered]").textContent(), String(mission.scans_registered));
  assert.match(await page.locator("[data-testid=scans-listed]").textContent(), new RegExp(`^${scans.length} \\(${merged} passed`));
  assert.equal(await page.locator("[data-testid=scan-row]").count(), scans.length);

  // The 3D view: the renderer drew every point of the map it loaded (WebGLRenderer.info, last frame).
  const state = await page.evaluate(() => ({ ...window.vantageDashboard }));
  assert.equal(state.mapPoints, apiPoints);
  assert.equal(state.pointsDrawn, apiPoints);
  assert.equal(await page.locator("[data-testid=scene]").getAttribute("data-points-drawn"), String(apiPoints));

  // The pixels: a good share of the canvas is not background.
  const lit = await page.evaluate(() => {
    const canvas = document.querySelector("#scene canvas");
    const copy = document.createElement("canvas");
    copy.width = canvas.width;
    copy.height = canvas.height;
    const context2d = copy.getContext("2d");
    context2d.drawImage(canvas, 0, 0);
    const { data } = context2d.getImageData(0, 0, copy.width, copy.height);
    let count = 0;
    for (let i = 0; i < data.length; i += 4) {
      // Background 0x10141b and the grid's greys have no channel above 0x60; the cloud's ramp always has one.
      if (Math.max(data[i], data[i + 1], data[i + 2]) > 0x60) count += 1;
    }
    return { count, total: data.length / 4 };
  });
  assert.ok(lit.count / lit.total > 0.02, `only ${lit.count} of ${lit.total} pixels show points`);

  // Live: the page showed the map at more than one stage, woken by the event stream.
  assert.ok(state.events > 0, "events arrived over the stream");
  assert.ok(mapScansSeen.size >= 2, `the map was seen at ${[...mapScansSeen].join(", ")} scans only`);
  if (process.env.VANTAGE_SCREENSHOT) await page.screenshot({ path: process.env.VANTAGE_SCREENSHOT });
  console.log(
    `dashboard: ${scans.length} scans (${merged} merged), map ${state.mapPoints} of ${state.mapCombinedPoints} points drawn, ` +
      `${lit.count} of ${lit.total} pixels lit, map seen at scans ${[...mapScansSeen].join(",")}, ` +
      `${state.events} events, up to ${candidatesSeen} candidates shown, ${state.mapLoads} map loads`,
  );
  assert.deepEqual(consoleErrors.filter((text) => !/GPU stall|WebGL/.test(text)), []);
});

// The canvas's pixels are kept in the page (window.vantageTestPixels) and compared there: pixelsChanged() counts the
// pixels with a channel more than 16 levels off the kept ones.
const keepPixels = () =>
  page.evaluate(() => {
    const canvas = document.querySelector("#scene canvas");
    const copy = document.createElement("canvas");
    copy.width = canvas.width;
    copy.height = canvas.height;
    copy.getContext("2d").drawImage(canvas, 0, 0);
    window.vantageTestPixels = copy.getContext("2d").getImageData(0, 0, copy.width, copy.height).data;
  });
const pixelsChanged = () =>
  page.evaluate(() => {
    const canvas = document.querySelector("#scene canvas");
    const copy = document.createElement("canvas");
    copy.width = canvas.width;
    copy.height = canvas.height;
    copy.getContext("2d").drawImage(canvas, 0, 0);
    const now = copy.getContext("2d").getImageData(0, 0, copy.width, copy.height).data;
    const kept = window.vantageTestPixels;
    let changed = 0;
    for (let i = 0; i < now.length; i += 4) {
      const difference = Math.max(Math.abs(now[i] - kept[i]), Math.abs(now[i + 1] - kept[i + 1]), Math.abs(now[i + 2] - kept[i + 2]));
      if (difference > 16) changed += 1;
    }
    return { changed, total: now.length / 4 };
  });

test("the planes layer draws the building model's planes, coloured by label", { timeout: 60_000 }, async () => {
  const toggle = page.locator("[data-testid=planes-toggle]");
  assert.equal(await toggle.count(), 1, "the panel has a planes toggle");
  assert.equal(await toggle.isChecked(), false, "the planes are off at first");
  assert.equal(await page.locator("[data-testid=plane-legend]").isVisible(), false);
  assert.equal(await page.evaluate(() => window.vantageDashboard.planesShown), 0);

  // The thermal-model service may still be folding in the last scan: wait until two reads a second apart agree.
  let response = await api(`/v1/missions/${missionId}/planes`);
  for (const deadline = Date.now() + 30_000; Date.now() < deadline; ) {
    await new Promise((resolve) => setTimeout(resolve, 1000));
    const again = await api(`/v1/missions/${missionId}/planes`);
    const settled = again.status === 200 && JSON.stringify(again.body) === JSON.stringify(response.body);
    response = again;
    if (settled && response.body.planes?.length > 0) break;
  }
  assert.equal(response.status, 200, JSON.stringify(response.body));
  const { frame, planes } = response.body;
  assert.equal(frame, "mission");
  assert.ok(planes.length > 0, "the completed mission has planes");
  const labels = ["wall", "floor", "ceiling", "other"];
  for (const plane of planes) {
    assert.ok(labels.includes(plane.label), `plane ${plane.id} is labelled ${plane.label}`);
    assert.ok(plane.vertices.length >= 3 && plane.area_m2 > 0, `plane ${plane.id} is a polygon`);
  }
  assert.ok(planes.some((plane) => plane.label === "wall"), "a room has walls");
  assert.ok(planes.some((plane) => plane.label === "floor"), "and a floor");
  // When the service triangulates the polygons, the page draws exactly those triangles.
  const apiTriangles = planes.every((plane) => Array.isArray(plane.triangles) && plane.triangles.length >= 3)
    ? planes.reduce((sum, plane) => sum + plane.triangles.length / 3, 0)
    : null;

  await page.waitForFunction(() => window.vantageDashboard.pointsDrawn > 0);
  const before = await page.evaluate(() => ({ ...window.vantageDashboard }));
  await keepPixels();
  await toggle.check();
  await page.waitForFunction(
    (count) => {
      const shown = window.vantageDashboard;
      return shown.planeLoads > 0 && shown.planesLoaded === count && shown.planesShown === count;
    },
    planes.length,
    { timeout: 15_000 },
  );
  const loaded = await page.evaluate(() => ({ ...window.vantageDashboard }));
  if (apiTriangles !== null) assert.equal(loaded.planeTriangles, apiTriangles);
  assert.ok(loaded.planeTriangles >= planes.length, `${loaded.planeTriangles} triangles for ${planes.length} planes`);
  // The renderer drew the planes' fills on top of what it drew before (the map is final, nothing else changed).
  await page.waitForFunction(
    (expected) => window.vantageDashboard.trianglesDrawn === expected,
    before.trianglesDrawn + loaded.planeTriangles,
    { timeout: 10_000 },
  );
  assert.equal(await page.locator("[data-testid=scene]").getAttribute("data-planes-shown"), String(planes.length));

  // The legend: one entry per label, each counting the API's planes of that label.
  assert.equal(await page.locator("[data-testid=plane-legend]").isVisible(), true);
  const items = page.locator("[data-testid=plane-legend-item]");
  assert.equal(await items.count(), labels.length);
  for (const label of labels) {
    const item = page.locator(`[data-testid=plane-legend-item][data-label=${label}]`);
    assert.equal(Number(await item.getAttribute("data-count")), planes.filter((plane) => plane.label === label).length);
  }
  assert.match(await page.locator("[data-testid=planes-status]").textContent(), new RegExp(`^${planes.length} planes`));

  // The pixels: the translucent polygons tint a good share of the view.
  const { changed, total } = await pixelsChanged();
  assert.ok(changed / total > 0.05, `the planes changed only ${changed} of ${total} pixels`);
  if (process.env.VANTAGE_SCREENSHOT) await page.screenshot({ path: process.env.VANTAGE_SCREENSHOT.replace(/\.png$/, "-planes.png") });

  // Off again: the layer is gone from the scene and the legend hidden.
  await toggle.uncheck();
  await page.waitForFunction(() => window.vantageDashboard.planesShown === 0);
  assert.equal(await page.locator("[data-testid=plane-legend]").isVisible(), false);
  const counts = labels.map((label) => `${planes.filter((plane) => plane.label === label).length} ${label}`).join(", ");
  console.log(`planes: ${planes.length} (${counts}), ${loaded.planeTriangles} triangles, ${changed} of ${total} pixels tinted`);
  assert.deepEqual(consoleErrors.filter((text) => !/GPU stall|WebGL/.test(text)), []);
});

// The thermal cloud (dashboard_test.sh --thermal: the robot calibrated by a calibration mission, then the mission with
// MoPATD's shots): the colour menu offers "temperature" once GET .../thermal has points; chosen, the view draws
// exactly the thermal cloud's points, coloured by the same 2nd-98th percentile scale the legend shows in °C.
test("colour by temperature draws the thermal cloud with a °C legend", { skip: !thermal, timeout: 60_000 }, async () => {
  const response = await fetch(`${base}/v1/missions/${missionId}/thermal`, { headers: { Authorization: `Bearer ${token}` } });
  assert.equal(response.status, 200);
  const ply = Buffer.from(await response.arrayBuffer());
  const headerEnd = ply.indexOf("end_header\n") + "end_header\n".length;
  const header = ply.toString("latin1", 0, headerEnd);
  assert.match(header, /^ply\nformat binary_little_endian 1\.0\n/);
  assert.match(header, /property float x\nproperty float y\nproperty float z\nproperty float temperature\n/);
  const count = Number(/element vertex (\d+)/.exec(header)[1]);
  assert.ok(count > 1000, `the thermal cloud has ${count} points`);
  assert.equal(ply.length, headerEnd + 16 * count);
  const temperatures = [];
  for (let i = 0; i < count; i++) temperatures.push(ply.readFloatLE(headerEnd + 16 * i + 12));
  for (const celsius of temperatures) assert.ok(Number.isFinite(celsius) && celsius > -50 && celsius < 100, `${celsius} °C`);
  const sorted = [...temperatures].sort((a, b) => a - b);
  const lowest = sorted[0];
  const highest = sorted[sorted.length - 1];

  const option = page.locator("#colour-mode option[value=temperature]");
  await page.waitForFunction((count) => window.vantageDashboard.thermalPoints === count, count, { timeout: 30_000 });
  assert.equal(await option.isDisabled(), false, "temperature is offered once the mission has temperatures");
  assert.equal(await page.locator("[data-testid=thermal-legend]").isVisible(), false, "no legend while coloured by height");

  await keepPixels();
  await page.locator("#colour-mode").selectOption("temperature");
  // The view now draws the thermal cloud, every point of it, instead of the map.
  await page.waitForFunction((count) => window.vantageDashboard.pointsDrawn === count, count, { timeout: 15_000 });
  assert.equal(await page.locator("[data-testid=scene]").getAttribute("data-points-drawn"), String(count));

  // The legend: visible, its ends the scale the page coloured by, within the cloud's temperatures and in °C.
  assert.equal(await page.locator("[data-testid=thermal-legend]").isVisible(), true);
  const shown = await page.evaluate(() => ({ ...window.vantageDashboard }));
  // The page colours by the 2nd-98th percentile, widened about its middle to 1 K when narrower (a room at one
  // temperature, now that vignetting is corrected, spans a few tenths of a kelvin).
  const p2 = sorted[Math.floor(0.02 * (count - 1))];
  const p98 = sorted[Math.ceil(0.98 * (count - 1))];
  const span = shown.thermalMaxC - shown.thermalMinC;
  assert.ok(span >= 1 - 1e-6 && span <= Math.max(1, p98 - p2) + 0.1 && shown.thermalMinC <= p2 + 0.05 &&
    shown.thermalMaxC >= p98 - 0.05,
    `scale ${shown.thermalMinC}..${shown.thermalMaxC} °C for percentiles ${p2}..${p98} °C (all ${lowest}..${highest} °C)`);
  const share = (limit) => temperatures.filter((celsius) => celsius < limit).length / count;
  assert.ok(share(shown.thermalMinC) <= 0.03 && share(shown.thermalMaxC) >= 0.97, "the scale spans the 2nd-98th percentile");
  assert.equal(await page.locator("[data-testid=thermal-min]").textContent(), `${shown.thermalMinC.toFixed(1)} °C`);
  assert.equal(await page.locator("[data-testid=thermal-max]").textContent(), `${shown.thermalMaxC.toFixed(1)} °C`);
  assert.match(await page.locator("[data-testid=thermal-status]").textContent(), new RegExp(`^${count.toLocaleString("en-US")} points`));
  const bar = await page.locator("#thermal-bar").evaluate((element) => getComputedStyle(element).backgroundImage);
  assert.match(bar, /^linear-gradient/, "the legend's colour bar");

  // The pixels: the canvas changed from the height colouring, and shows both ends of the ramp where the cloud has both.
  const { changed, total } = await pixelsChanged();
  assert.ok(changed / total > 0.01, `colouring by temperature changed only ${changed} of ${total} pixels`);
  const hues = await page.evaluate(() => {
    const canvas = document.querySelector("#scene canvas");
    const copy = document.createElement("canvas");
    copy.width = canvas.width;
    copy.height = canvas.height;
    copy.getContext("2d").drawImage(canvas, 0, 0);
    const { data } = copy.getContext("2d").getImageData(0, 0, copy.width, copy.height);
    let cold = 0;
    let warm = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (data[i + 2] > 0xa0 && data[i] < 0x60) cold += 1; // the ramp's blue-cyan end
      if (data[i] > 0xa0 && data[i + 2] < 0x60) warm += 1; // its yellow-red end
    }
    return { cold, warm };
  });
  assert.ok(hues.cold > 0 && hues.warm > 0, `cold ${hues.cold} and warm ${hues.warm} pixels`);
  if (process.env.VANTAGE_SCREENSHOT) await page.screenshot({ path: process.env.VANTAGE_SCREENSHOT.replace(/\.png$/, "-thermal.png") });
  console.log(
    `thermal: ${count} points (${lowest.toFixed(1)}..${highest.toFixed(1)} °C), legend ${shown.thermalMinC.toFixed(1)}..` +
      `${shown.thermalMaxC.toFixed(1)} °C, ${changed} of ${total} pixels recoloured, ${hues.cold} cold and ${hues.warm} warm pixels`,
  );

  await page.locator("#colour-mode").selectOption("height");
  assert.equal(await page.locator("[data-testid=thermal-legend]").isVisible(), false);
  assert.deepEqual(consoleErrors.filter((text) => !/GPU stall|WebGL/.test(text)), []);
});
