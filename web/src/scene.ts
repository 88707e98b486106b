// The live 3D view: the combined map as points (mission frame, z up), the scan positions, the robot at its last
// scan, the planned path, the next pose and the planner's top candidates; the building model's planes when shown.
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

import type { Candidate, Plan, PlaneRecord, ScanRecord } from "./api";
import { colourByHeight, colourByIntensity, colourByTemperature, temperatureScale, type TemperatureScale } from "./colors";
import { disposeTree } from "./dispose";
import type { MapCloud } from "./map_format";
import { PlanesLayer, type PlaneCounts } from "./planes";
import type { ThermalCloud } from "./thermal_format";

export type ColourMode = "height" | "intensity" | "temperature";

export interface SceneStats {
  pointsDrawn: number; // points the renderer drew in its last frame (WebGLRenderer.info)
  trianglesDrawn: number; // triangles it drew in that frame (the planes' fills, the markers)
  frames: number;
}

const kScanPassed = 0x3ddc84;
const kScanFailed = 0xff4d4d;
const kRobot = 0xffa31a;
const kPath = 0xff3ea5;

export class MissionScene {
  readonly stats: SceneStats = { pointsDrawn: 0, trianglesDrawn: 0, frames: 0 };
  private readonly renderer: THREE.WebGLRenderer;
  private readonly scene = new THREE.Scene();
  private readonly camera = new THREE.PerspectiveCamera(55, 1, 0.05, 500);
  private readonly controls: OrbitControls;
  private readonly cloud: THREE.Points;
  private readonly overlay = new THREE.Group(); // scans, robot, path, candidates: rebuilt on every update
  private readonly grid = new THREE.Group();
  private map: MapCloud | null = null;
  private colourMode: ColourMode = "height";
  private thermal: ThermalCloud | null = null; // drawn instead of the map while colouring by temperature
  private thermalScale: TemperatureScale | null = null;
  private framed = false;
  private sectionShare = 0.85; // of the map's height, from the floor: the ceiling is cut away to look inside
  private readonly sectionPlane = new THREE.Plane(new THREE.Vector3(0, 0, -1), 0);
  private readonly planes = new PlanesLayer([this.sectionPlane]); // cut by the same section as the cloud
  private renderQueued = false;

  constructor(private readonly container: HTMLElement) {
    // preserveDrawingBuffer lets a test (or a screenshot) read back what was drawn.
    this.renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.setClearColor(0x10141b);
    this.renderer.localClippingEnabled = true;
    container.appendChild(this.renderer.domElement);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(12, -12, 10);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener("change", () => this.requestRender());
    const material = new THREE.PointsMaterial({ size: 0.05, vertexColors: true, sizeAttenuation: true });
    material.clippingPlanes = [this.sectionPlane];
    this.cloud = new THREE.Points(new THREE.BufferGeometry(), material);
    this.cloud.frustumCulled = false;
    this.scene.add(this.cloud, this.overlay, this.grid, this.planes.group);
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  setMap(map: MapCloud): void {
    this.map = map;
    const geometry = new THREE.BufferGeometry();
    const thermal = this.colourMode === "temperature" ? this.thermal : null;
    if (thermal && this.thermalScale) {
      // The thermal cloud holds only the points with a temperature (the service's 5 cm voxels of them).
      geometry.setAttribute("position", new THREE.BufferAttribute(thermal.positions, 3));
      geometry.setAttribute("color", new THREE.BufferAttribute(colourByTemperature(thermal.temperatures, thermal.count, this.thermalScale), 3));
    } else {
      geometry.setAttribute("position", new THREE.BufferAttribute(map.positions, 3));
      geometry.setAttribute("color", new THREE.BufferAttribute(this.colours(map), 3));
    }
    geometry.computeBoundingBox();
    this.cloud.geometry.dispose();
    this.cloud.geometry = geometry;
    (this.cloud.material as THREE.PointsMaterial).size = Math.max(0.02, map.voxelM);
    if (!this.framed && map.count > 0) this.frame(geometry.boundingBox!);
    this.updateSection();
  }

  // Share of the map's height (0..1, from its lowest point) above which points are not drawn.
  setSection(share: number): void {
    this.sectionShare = share;
    this.updateSection();
  }

  private updateSection(): void {
    const box = this.cloud.geometry.boundingBox;
    const top = box ? box.min.z + this.sectionShare * (box.max.z - box.min.z) + 1e-3 : 1e9;
    this.sectionPlane.constant = this.sectionShare >= 1 ? 1e9 : top;
    this.requestRender();
  }

  // The mission's thermal cloud; its colour scale (what the legend shows) from its temperatures.
  setThermal(thermal: ThermalCloud): TemperatureScale | null {
    this.thermal = thermal.count > 0 ? thermal : null;
    this.thermalScale = this.thermal ? temperatureScale(thermal.temperatures) : null;
    if (this.map && this.colourMode === "temperature") this.setMap(this.map);
    return this.thermalScale;
  }

  hasThermal(): boolean {
    return this.thermal != null;
  }

  setColourMode(mode: ColourMode): void {
    this.colourMode = mode;
    if (this.map) this.setMap(this.map);
  }

  setPlanes(planes: PlaneRecord[]): void {
    this.planes.setPlanes(planes);
    this.requestRender();
  }

  setPlanesVisible(visible: boolean): void {
    this.planes.setVisible(visible);
    this.requestRender();
  }

  planeCounts(): PlaneCounts {
    return this.planes.counts();
  }

  hasIntensity(): boolean {
    return this.map?.intensities != null;
  }

  setMission(scans: ScanRecord[], plan: Plan | null): void {
    for (const child of [...this.overlay.children]) disposeTree(child);
    this.overlay.clear();
    const registered = scans.filter((scan) => scan.estimated_pose && scan.quality);
    const last = registered.length > 0 ? registered[registered.length - 1] : null;
    const floorZ = last?.estimated_pose ? last.estimated_pose.z - (plan?.scanner_height_m ?? 0) : 0;
    for (const scan of registered) {
      const pose = scan.estimated_pose!;
      const marker = new THREE.Mesh(
        new THREE.SphereGeometry(0.12, 12, 8),
        new THREE.MeshBasicMaterial({ color: scan.quality!.passed ? kScanPassed : kScanFailed }),
      );
      marker.position.set(pose.x, pose.y, pose.z);
      this.overlay.add(marker);
      const stem = line([new THREE.Vector3(pose.x, pose.y, floorZ), new THREE.Vector3(pose.x, pose.y, pose.z)], 0x888888);
      this.overlay.add(stem);
    }
    if (last?.estimated_pose) {
      const pose = last.estimated_pose;
      const yaw = Math.atan2(2 * (pose.qw * pose.qz + pose.qx * pose.qy), 1 - 2 * (pose.qy * pose.qy + pose.qz * pose.qz));
      this.overlay.add(arrow(pose.x, pose.y, floorZ + 0.02, yaw, kRobot, 0.6));
    }
    if (plan && !plan.stop) {
      const z = floorZ + 0.05;
      const points = plan.path.map((p) => new THREE.Vector3(p.x, p.y, z));
      if (plan.next_pose) points.push(new THREE.Vector3(plan.next_pose.x, plan.next_pose.y, z));
      if (points.length >= 2) this.overlay.add(line(points, kPath));
      if (plan.next_pose) this.overlay.add(arrow(plan.next_pose.x, plan.next_pose.y, z, plan.next_pose.yaw_rad, kPath, 0.5));
      this.addCandidates(plan.top_candidates, z);
    }
    this.setGrid(floorZ);
    this.requestRender();
  }

  private addCandidates(candidates: Candidate[], z: number): void {
    const best = Math.max(...candidates.map((c) => c.score), 1e-9);
    for (const candidate of candidates) {
      const t = Math.max(candidate.score, 0) / best;
      const disc = new THREE.Mesh(
        new THREE.CircleGeometry(0.08 + 0.17 * t, 20),
        new THREE.MeshBasicMaterial({ color: new THREE.Color().setHSL(0.15 - 0.15 * t, 1, 0.55), transparent: true, opacity: 0.85 }),
      );
      disc.position.set(candidate.x, candidate.y, z);
      this.overlay.add(disc);
    }
  }

  private setGrid(z: number): void {
    for (const child of [...this.grid.children]) disposeTree(child);
    this.grid.clear();
    const grid = new THREE.GridHelper(60, 60, 0x33404f, 0x1d2530);
    grid.rotation.x = Math.PI / 2; // GridHelper lies in XZ; the mission frame's floor is XY
    grid.position.z = z;
    this.grid.add(grid);
  }

  private colours(map: MapCloud): Float32Array {
    if (this.colourMode === "intensity" && map.intensities) return colourByIntensity(map.intensities, map.count);
    return colourByHeight(map.positions, map.count);
  }

  private frame(box: THREE.Box3): void {
    const center = box.getCenter(new THREE.Vector3());
    const size = box.getSize(new THREE.Vector3());
    const radius = Math.max(size.x, size.y, size.z, 2);
    this.controls.target.copy(center);
    this.camera.position.set(center.x + radius * 0.6, center.y - radius * 0.9, center.z + radius * 0.9);
    this.controls.update();
    this.framed = true;
  }

  private resize(): void {
    const width = Math.max(this.container.clientWidth, 1);
    const height = Math.max(this.container.clientHeight, 1);
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  private requestRender(): void {
    if (this.renderQueued) return;
    this.renderQueued = true;
    requestAnimationFrame(() => {
      this.renderQueued = false;
      this.renderer.render(this.scene, this.camera);
      this.stats.pointsDrawn = this.renderer.info.render.points;
      this.stats.trianglesDrawn = this.renderer.info.render.triangles;
      this.stats.frames += 1;
      this.container.dataset.pointsDrawn = String(this.stats.pointsDrawn);
      this.container.dataset.planesShown = String(this.planes.counts().shown);
    });
  }
}

function line(points: THREE.Vector3[], color: number): THREE.Line {
  return new THREE.Line(new THREE.BufferGeometry().setFromPoints(points), new THREE.LineBasicMaterial({ color }));
}

// A flat arrow on the floor: where the robot stands and which way it faces.
function arrow(x: number, y: number, z: number, yaw: number, color: number, length: number): THREE.Mesh {
  const shape = new THREE.Shape();
  shape.moveTo(length * 0.6, 0);
  shape.lineTo(-length * 0.4, length * 0.3);
  shape.lineTo(-length * 0.2, 0);
  shape.lineTo(-length * 0.4, -length * 0.3);
  shape.closePath();
  const mesh = new THREE.Mesh(new THREE.ShapeGeometry(shape), new THREE.MeshBasicMaterial({ color, side: THREE.DoubleSide }));
  mesh.position.set(x, y, z);
  mesh.rotation.z = yaw;
  return mesh;
}
