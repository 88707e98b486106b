// The dashboard: the mission list, the chosen mission followed live (Server-Sent Events wake a refresh), and the
// combined map in 3D, with the building model's planes over it when the operator turns them on. The operator token comes in the URL fragment (#token=..., never sent to the server in the
// URL), is kept in this tab's sessionStorage and removed from the address bar.
import "./style.css";

import { Api, ApiError, type Mission, type Plans, type ScanRecord } from "./api";
import { followMission, type MissionEvent } from "./event_stream";
import { temperatureGradientCss } from "./colors";
import { decodeMap } from "./map_format";
import { isTerminal, renderDetails, renderMissionList, renderPlaneLegend, renderRobotList } from "./panels";
import { MissionScene, type ColourMode } from "./scene";
import { decodeThermalPly } from "./thermal_format";

// What the dashboard shows, readable by a test (window.vantageDashboard) and by a curious operator.
interface DashboardState {
  missionId: string | null;
  missionState: string | null;
  missionsListed: number;
  scansListed: number;
  mapPoints: number;
  mapCombinedPoints: number;
  mapScans: number;
  mapLoads: number;
  events: number;
  pointsDrawn: number;
  planesLoaded: number; // planes in the last GET .../planes
  planeLoads: number;
  planeTriangles: number; // triangles of the loaded planes' fills
  planesShown: number; // plane meshes in the 3D view (0 while the layer is off)
  trianglesDrawn: number; // triangles the renderer drew in its last frame
  planesError: string | null;
  thermalPoints: number; // points of the last GET .../thermal (those with a temperature)
  thermalLoads: number;
  thermalMinC: number | null; // the colour scale the legend shows
  thermalMaxC: number | null;
}

// The events after which the planes may have changed: the mission service stored new planes (planes.updated, after
// it synced the thermal model at a plan step), a scan merged, the pose graph moved scans, a plan made.
const kPlaneEvents = new Set(["planes.updated", "scan.registered", "poses.refined", "plan.created"]);
const planesMayHaveChanged = (event: MissionEvent): boolean => kPlaneEvents.has(event.type);

declare global {
  interface Window {
    vantageDashboard: DashboardState;
  }
}

const byId = <T extends HTMLElement>(id: string): T => document.getElementById(id) as T;

function readToken(): string | null {
  const fragment = new URLSearchParams(location.hash.slice(1));
  const fromUrl = fragment.get("token");
  if (fromUrl) {
    sessionStorage.setItem("vantage-token", fromUrl);
    fragment.delete("token");
    const rest = fragment.toString();
    history.replaceState(null, "", location.pathname + location.search + (rest ? `#${rest}` : ""));
  }
  return sessionStorage.getItem("vantage-token");
}

function askToken(): Promise<string> {
  const dialog = byId<HTMLDialogElement>("login");
  const input = byId<HTMLInputElement>("token-input");
  return new Promise((resolve) => {
    dialog.addEventListener(
      "close",
      () => {
        sessionStorage.setItem("vantage-token", input.value.trim());
        resolve(input.value.trim());
      },
      { once: true },
    );
    dialog.showModal();
  });
}

class Dashboard {
  private readonly scene = new MissionScene(byId("scene"));
  private readonly state: DashboardState = {
    missionId: new URLSearchParams(location.hash.slice(1)).get("mission"),
    missionState: null,
    missionsListed: 0,
    scansListed: 0,
    mapPoints: 0,
    mapCombinedPoints: 0,
    mapScans: 0,
    mapLoads: 0,
    events: 0,
    pointsDrawn: 0,
    planesLoaded: 0,
    planeLoads: 0,
    planeTriangles: 0,
    planesShown: 0,
    trianglesDrawn: 0,
    planesError: null,
    thermalPoints: 0,
    thermalLoads: 0,
    thermalMinC: null,
    thermalMaxC: null,
  };
  private missions: Mission[] = [];
  private stopFollowing: (() => void) | null = null;
  private refreshTimer: number | undefined;
  private mapTimer: number | undefined;
  private mapInFlight = false;
  private mapWanted = false;
  private lastMapSignature = "";
  private readonly planesToggle = byId<HTMLInputElement>("show-planes");
  private planesTimer: number | undefined;
  private thermalTimer: number | undefined;
  private thermalRequests = 0; // only the latest GET .../thermal's answer is shown
  private planesInFlight = false;
  private planesWanted = false;
  private planesStale = true; // changed since the last load, which waits until the layer is shown

  constructor(private readonly api: Api) {
    const scene = this.scene;
    const state = this.state;
    window.vantageDashboard = new Proxy(state, {
      get: (target, key) => {
        if (key === "pointsDrawn") return scene.stats.pointsDrawn;
        if (key === "trianglesDrawn") return scene.stats.trianglesDrawn;
        if (key === "planesShown") return scene.planeCounts().shown;
        return target[key as keyof DashboardState];
      },
    });
    this.planesToggle.checked = false;
    this.planesToggle.addEventListener("change", () => {
      const shown = this.planesToggle.checked;
      this.scene.setPlanesVisible(shown);
      byId("plane-legend").hidden = !shown;
      if (shown && this.planesStale) this.schedulePlanes(0);
    });
    byId<HTMLSelectElement>("colour-mode").addEventListener("change", (event) => {
      const mode = (event.target as HTMLSelectElement).value as ColourMode;
      byId("thermal-legend").hidden = mode !== "temperature";
      this.scene.setColourMode(mode);
    });
    byId("thermal-bar").style.background = temperatureGradientCss();
    const section = byId<HTMLInputElement>("section");
    section.addEventListener("input", () => this.scene.setSection(Number(section.value) / 100));
    byId<HTMLSelectElement>("point-budget").addEventListener("change", () => {
      this.lastMapSignature = "";
      this.scheduleMap(0);
    });
  }

  async start(): Promise<void> {
    await this.refreshLists();
    window.setInterval(() => void this.refreshLists().catch(() => undefined), 5000);
  }

  private setConnection(text: string, ok: boolean): void {
    const connection = byId("connection");
    connection.textContent = text;
    connection.className = ok ? "ok" : "bad";
  }

  private async refreshLists(): Promise<void> {
    const [{ missions }, { robots }] = await Promise.all([this.api.missions(), this.api.robots()]);
    missions.sort((a, b) => b.created_at.localeCompare(a.created_at));
    this.missions = missions;
    this.state.missionsListed = missions.length;
    renderRobotList(byId("robots"), robots);
    if (!this.state.missionId && missions.length > 0) {
      const running = missions.find((mission) => !isTerminal(mission.state));
      this.select((running ?? missions[0]).mission_id);
      return;
    }
    this.renderList();
  }

  private renderList(): void {
    renderMissionList(byId("missions"), this.missions, this.state.missionId, (id) => this.select(id));
  }

  private select(missionId: string): void {
    this.state.missionId = missionId;
    this.lastMapSignature = "";
    history.replaceState(null, "", `#mission=${encodeURIComponent(missionId)}`);
    this.renderList();
    this.stopFollowing?.();
    this.stopFollowing = followMission(missionId, this.api.headers(), {
      onEvent: (event) => {
        this.state.events += 1;
        this.scheduleRefresh();
        if (planesMayHaveChanged(event)) this.schedulePlanes(750);
        // The thermal results are stored after each modelled scan, possibly after the last map reload.
        if (event.type === "thermal.updated") this.scheduleThermal(750);
      },
      onEnd: () => {
        this.scheduleRefresh();
        this.schedulePlanes(0);
        this.scheduleThermal(0);
      },
      onStatus: (status) =>
        this.setConnection(
          status === "live" ? "live" : status === "ended" ? "mission ended" : "reconnecting…",
          status !== "reconnecting",
        ),
    });
    this.scheduleRefresh(0);
    this.scene.setPlanes([]);
    this.state.planesLoaded = 0;
    this.state.planeTriangles = 0;
    renderPlaneLegend(byId("plane-legend-items"), []);
    this.schedulePlanes(0);
  }

  // Events come in bursts (stored, registered, refined, planned): one refresh per burst.
  private scheduleRefresh(delayMs = 250): void {
    window.clearTimeout(this.refreshTimer);
    this.refreshTimer = window.setTimeout(() => void this.refreshMission(), delayMs);
  }

  private async refreshMission(): Promise<void> {
    const id = this.state.missionId;
    if (!id) return;
    try {
      const [mission, { scans }, plans] = await Promise.all([this.api.mission(id), this.api.scans(id), this.api.plans(id)]);
      if (id !== this.state.missionId) return;
      this.showMission(mission, scans, plans);
    } catch (error) {
      this.showError(error);
    }
  }

  private showMission(mission: Mission, scans: ScanRecord[], plans: Plans): void {
    this.state.missionState = mission.state;
    this.state.scansListed = scans.length;
    const index = this.missions.findIndex((m) => m.mission_id === mission.mission_id);
    if (index >= 0) this.missions[index] = mission;
    this.renderList();
    renderDetails(byId("details"), mission, scans, plans, () => void this.abort(mission.mission_id));
    this.scene.setMission(scans, plans.latest);
    // The map changes when a scan is merged or the pose graph moves scans: reload only then.
    const signature = scans
      .filter((scan) => scan.quality?.passed && scan.estimated_pose)
      .map((scan) => `${scan.header.scan_id}@${JSON.stringify(scan.estimated_pose)}`)
      .join("|");
    if (signature !== this.lastMapSignature) {
      this.lastMapSignature = signature;
      this.scheduleMap(signature ? 500 : 0);
    }
  }

  private scheduleMap(delayMs: number): void {
    window.clearTimeout(this.mapTimer);
    this.mapTimer = window.setTimeout(() => void this.loadMap(), delayMs);
  }

  private async loadMap(): Promise<void> {
    const id = this.state.missionId;
    if (!id) return;
    if (this.mapInFlight) {
      this.mapWanted = true;
      return;
    }
    this.mapInFlight = true;
    const status = byId("map-status");
    try {
      const budget = Number(byId<HTMLSelectElement>("point-budget").value);
      status.textContent = "loading map…";
      const map = decodeMap(await this.api.map(id, budget));
      if (id === this.state.missionId) {
        this.scene.setMap(map);
        this.state.mapPoints = map.count;
        this.state.mapCombinedPoints = map.combinedPoints;
        this.state.mapScans = map.scans;
        this.state.mapLoads += 1;
        byId<HTMLOptionElement>("colour-mode").querySelector<HTMLOptionElement>("option[value=intensity]")!.disabled =
          !this.scene.hasIntensity();
        status.textContent =
          `${map.count.toLocaleString()} of ${map.combinedPoints.toLocaleString()} points · ` +
          `${(map.voxelM * 100).toFixed(0)} cm voxels · ${map.scans} scans`;
        status.dataset.points = String(map.count);
        void this.loadThermal(id);
      }
    } catch (error) {
      status.textContent = `map: ${error instanceof Error ? error.message : String(error)}`;
    } finally {
      this.mapInFlight = false;
      if (this.mapWanted) {
        this.mapWanted = false;
        this.scheduleMap(0);
      }
    }
  }

  // The thermal cloud (GET .../thermal) beside the map: "temperature" in the colour menu once it has points.
  private scheduleThermal(delayMs: number): void {
    window.clearTimeout(this.thermalTimer);
    this.thermalTimer = window.setTimeout(() => {
      if (this.state.missionId) void this.loadThermal(this.state.missionId);
    }, delayMs);
  }

  private async loadThermal(id: string): Promise<void> {
    const status = byId("thermal-status");
    const request = ++this.thermalRequests;
    try {
      const thermal = decodeThermalPly(await this.api.thermal(id));
      if (id !== this.state.missionId || request !== this.thermalRequests) return;
      const scale = this.scene.setThermal(thermal);
      this.state.thermalPoints = thermal.count;
      this.state.thermalLoads += 1;
      this.state.thermalMinC = scale?.minC ?? null;
      this.state.thermalMaxC = scale?.maxC ?? null;
      byId<HTMLOptionElement>("colour-mode").querySelector<HTMLOptionElement>("option[value=temperature]")!.disabled =
        !this.scene.hasThermal();
      byId("thermal-min").textContent = scale ? `${scale.minC.toFixed(1)} °C` : "";
      byId("thermal-max").textContent = scale ? `${scale.maxC.toFixed(1)} °C` : "";
      status.textContent = thermal.count
        ? `${thermal.count.toLocaleString()} points with a temperature`
        : "no temperatures (no shots or no calibration)";
    } catch (error) {
      status.textContent = `thermal: ${error instanceof Error ? error.message : String(error)}`;
    }
  }

  private schedulePlanes(delayMs: number): void {
    this.planesStale = true;
    window.clearTimeout(this.planesTimer);
    this.planesTimer = window.setTimeout(() => void this.loadPlanes(), delayMs);
  }

  // Loads the planes only while they are shown; otherwise they stay stale until the layer is turned on.
  private async loadPlanes(): Promise<void> {
    const id = this.state.missionId;
    if (!id || !this.planesToggle.checked) return;
    if (this.planesInFlight) {
      this.planesWanted = true;
      return;
    }
    this.planesInFlight = true;
    this.planesStale = false;
    const status = byId("planes-status");
    try {
      const { planes } = await this.api.planes(id);
      if (id === this.state.missionId) {
        this.scene.setPlanes(planes);
        renderPlaneLegend(byId("plane-legend-items"), planes);
        this.state.planesLoaded = planes.length;
        this.state.planeLoads += 1;
        this.state.planeTriangles = this.scene.planeCounts().triangles;
        this.state.planesError = null;
        const area = planes.reduce((sum, plane) => sum + plane.area_m2, 0);
        status.textContent = planes.length ? `${planes.length} planes · ${area.toFixed(0)} m²` : "no planes yet";
      }
    } catch (error) {
      if (error instanceof ApiError && error.status === 401) return this.showError(error);
      this.planesStale = true;
      this.state.planesError = error instanceof Error ? error.message : String(error);
      status.textContent = `planes: ${this.state.planesError}`;
    } finally {
      this.planesInFlight = false;
      if (this.planesWanted) {
        this.planesWanted = false;
        this.schedulePlanes(0);
      }
    }
  }

  private async abort(id: string): Promise<void> {
    try {
      await this.api.abort(id);
      this.scheduleRefresh(0);
    } catch (error) {
      this.showError(error);
    }
  }

  private showError(error: unknown): void {
    if (error instanceof ApiError && error.status === 401) {
      sessionStorage.removeItem("vantage-token");
      location.reload();
      return;
    }
    this.setConnection(error instanceof Error ? error.message : String(error), false);
  }
}

async function main(): Promise<void> {
  let token = readToken() ?? (await askToken());
  for (;;) {
    const api = new Api(token);
    try {
      await api.robots();
      await new Dashboard(api).start();
      return;
    } catch (error) {
      if (!(error instanceof ApiError) || error.status !== 401) {
        byId("connection").textContent = `cannot reach the mission service: ${String(error)}`;
        return;
      }
      token = await askToken();
    }
  }
}

void main();
