// The dashboard's side panels: the mission and robot lists, and the chosen mission's state, progress, latest plan
// and scans. Plain DOM; every figure the test reads has a data-testid.
import type { Mission, PlaneRecord, Plans, Robot, ScanRecord } from "./api";
import { kPlaneColours, kPlaneLabels, labelOf } from "./planes";

const kTerminal = new Set(["MISSION_STATE_COMPLETED", "MISSION_STATE_ABORTED", "MISSION_STATE_FAILED"]);

export function isTerminal(state: string): boolean {
  return kTerminal.has(state);
}

function label(enumValue: string, prefix: string): string {
  return enumValue.startsWith(prefix) ? enumValue.slice(prefix.length).toLowerCase() : enumValue.toLowerCase();
}

export const stateLabel = (state: string): string => label(state, "MISSION_STATE_");
const phaseLabel = (phase: string): string => label(phase, "PHASE_");

function element<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attributes: Record<string, string> = {},
  text = "",
): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  for (const [name, value] of Object.entries(attributes)) node.setAttribute(name, value);
  if (text) node.textContent = text;
  return node;
}

export function renderMissionList(
  list: HTMLElement,
  missions: Mission[],
  selected: string | null,
  onSelect: (id: string) => void,
): void {
  list.replaceChildren(
    ...missions.map((mission) => {
      const item = element("li", { "data-testid": "mission-item", "data-mission-id": mission.mission_id });
      if (mission.mission_id === selected) item.classList.add("selected");
      item.append(
        element("span", { class: "name" }, mission.name || mission.mission_id.slice(0, 8)),
        element("span", { class: `state ${stateLabel(mission.state)}` }, stateLabel(mission.state)),
        element("span", { class: "count" }, `${mission.scans_registered}/${mission.scans_stored} scans`),
      );
      item.addEventListener("click", () => onSelect(mission.mission_id));
      return item;
    }),
  );
  if (missions.length === 0) list.replaceChildren(element("li", { class: "hint" }, "no missions yet"));
}

export function renderRobotList(list: HTMLElement, robots: Robot[]): void {
  list.replaceChildren(
    ...robots.map((robot) =>
      element("li", { "data-testid": "robot-item" }, `${robot.name} · ${robot.status || "?"} · seen ${time(robot.last_seen_at)}`),
    ),
  );
  if (robots.length === 0) list.replaceChildren(element("li", { class: "hint" }, "no robots registered"));
}

function time(iso: string): string {
  if (!iso) return "never";
  const date = new Date(iso);
  return Number.isNaN(date.getTime()) ? iso : date.toLocaleTimeString();
}

// The unknown-voxel curve: what the planner still cannot see, plan by plan (falls as the building is covered).
function unknownCurve(plans: Plans): SVGSVGElement {
  const values = plans.history.map((plan) => Number(plan.unknown_voxels));
  const svg = document.createElementNS("http://www.w3.org/2000/svg", "svg");
  svg.setAttribute("viewBox", "0 0 200 60");
  svg.setAttribute("class", "curve");
  svg.setAttribute("data-testid", "unknown-curve");
  if (values.length >= 1) {
    const max = Math.max(...values, 1);
    const points = values.map((v, i) => `${values.length === 1 ? 100 : (i / (values.length - 1)) * 196 + 2},${58 - (v / max) * 54}`);
    const polyline = document.createElementNS("http://www.w3.org/2000/svg", "polyline");
    polyline.setAttribute("points", points.join(" "));
    svg.appendChild(polyline);
    for (const point of points) {
      const [cx, cy] = point.split(",");
      const dot = document.createElementNS("http://www.w3.org/2000/svg", "circle");
      dot.setAttribute("cx", cx);
      dot.setAttribute("cy", cy);
      dot.setAttribute("r", "1.8");
      svg.appendChild(dot);
    }
  }
  return svg;
}

function figure(name: string, value: string, testId?: string): HTMLElement {
  const row = element("div", { class: "figure" });
  row.append(element("span", { class: "figure-name" }, name), element("span", testId ? { "data-testid": testId } : {}, value));
  return row;
}

export function renderDetails(
  panel: HTMLElement,
  mission: Mission,
  scans: ScanRecord[],
  plans: Plans,
  onAbort: () => void,
): void {
  const registered = scans.filter((scan) => scan.registered).length;
  const passed = scans.filter((scan) => scan.quality?.passed).length;
  const history = plans.history.map((plan) => Number(plan.unknown_voxels));
  const first = history.length > 0 ? history[0] : 0;
  const last = history.length > 0 ? history[history.length - 1] : 0;
  const explored = first > 0 ? Math.max(0, 1 - last / first) : 0;
  const maxScans = mission.settings.planner?.max_scans ?? 0;

  const header = element("div", { class: "mission-head" });
  header.append(
    element("h2", { "data-testid": "mission-name" }, mission.name || "mission"),
    element("span", { class: `state ${stateLabel(mission.state)}`, "data-testid": "mission-state" }, stateLabel(mission.state)),
  );
  const figures = element("div", { class: "figures" });
  figures.append(
    figure("phase", phaseLabel(mission.phase)),
    figure("scans stored", String(mission.scans_stored), "scans-stored"),
    figure("scans registered", String(mission.scans_registered), "scans-registered"),
    figure("scans listed", `${scans.length} (${passed} passed the gate)`, "scans-listed"),
    figure("unknown voxels", history.length ? last.toLocaleString() : "–", "unknown-voxels"),
    figure("explored", history.length ? `${(explored * 100).toFixed(1)} % of the first plan's unknown` : "–", "explored"),
  );
  const progress = element("progress", { max: String(Math.max(maxScans, 1)), value: String(registered), "data-testid": "scan-progress" });
  const progressLabel = element("div", { class: "hint" }, maxScans ? `${registered} of at most ${maxScans} scans` : "");

  const plan = plans.latest;
  const planBox = element("div", { class: "plan", "data-testid": "latest-plan" });
  if (!plan) {
    planBox.append(element("p", { class: "hint" }, "no plan yet"));
  } else if (plan.stop) {
    planBox.append(element("p", {}, `stopped after scan ${plan.after_scan}: ${plan.stop_reason || "done"}`));
  } else {
    planBox.append(
      figure("after scan", String(plan.after_scan)),
      figure("next pose", plan.next_pose ? `${plan.next_pose.x.toFixed(2)}, ${plan.next_pose.y.toFixed(2)} m` : "–"),
      figure("path", `${plan.path_length_m.toFixed(2)} m, ${plan.path.length} waypoints`),
      figure("gain", plan.gain.toFixed(1)),
      figure("candidates", String(plan.top_candidates.length), "candidate-count"),
      figure("planning", `${plan.planning_time_s.toFixed(2)} s (${plans.latest_kind ?? "nbv"})`),
    );
  }

  const table = element("table", { class: "scans", "data-testid": "scan-table" });
  const head = element("tr");
  for (const name of ["#", "points", "fitness", "rmse mm", "overlap", "gate"]) head.append(element("th", {}, name));
  table.append(head);
  for (const scan of scans) {
    const quality = scan.quality;
    const row = element("tr", { "data-testid": "scan-row" });
    row.append(
      element("td", {}, String(scan.header.sequence)),
      element("td", {}, Number(scan.header.point_count).toLocaleString()),
      element("td", {}, quality ? quality.fitness.toFixed(3) : "–"),
      element("td", {}, quality ? (quality.inlier_rmse_m * 1000).toFixed(1) : "–"),
      element("td", {}, quality ? quality.overlap.toFixed(2) : "–"),
      element("td", { class: quality ? (quality.passed ? "ok" : "bad") : "" }, quality ? (quality.passed ? "passed" : quality.reason || "failed") : scan.complete ? "pending" : "uploading"),
    );
    table.append(row);
  }

  const children: Node[] = [header, figures, progress, progressLabel, element("h3", {}, "Unknown voxels per plan"), unknownCurve(plans), element("h3", {}, "Latest plan"), planBox, element("h3", {}, "Scans"), table];
  if (!isTerminal(mission.state)) {
    const abort = element("button", { class: "abort", "data-testid": "abort" }, "Abort mission");
    abort.addEventListener("click", () => {
      if (confirm("Abort this mission?")) onAbort();
    });
    children.push(abort);
  } else if (mission.stop_reason) {
    children.push(element("p", { class: "hint" }, `ended: ${mission.stop_reason}`));
  }
  panel.replaceChildren(...children);
}

// The planes' legend: each label's colour, how many planes carry it and their area.
export function renderPlaneLegend(list: HTMLElement, planes: PlaneRecord[]): void {
  list.replaceChildren(
    ...kPlaneLabels.map((name) => {
      const labelled = planes.filter((plane) => labelOf(plane) === name);
      const area = labelled.reduce((sum, plane) => sum + plane.area_m2, 0);
      const item = element("li", { "data-testid": "plane-legend-item", "data-label": name, "data-count": String(labelled.length) });
      const swatch = element("span", { class: "swatch" });
      swatch.style.background = `#${kPlaneColours[name].toString(16).padStart(6, "0")}`;
      item.append(swatch, element("span", {}, name), element("span", { class: "count" }, `${labelled.length} · ${area.toFixed(0)} m²`));
      return item;
    }),
  );
}
