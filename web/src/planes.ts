// The building model's planes over the point cloud: each plane a translucent filled polygon (its holes left open)
// with its outline, coloured by label. The planes arrive in the mission frame, like the map.
import * as THREE from "three";

import type { PlaneRecord } from "./api";
import { disposeTree } from "./dispose";

export const kPlaneLabels = ["wall", "floor", "ceiling", "other"] as const;
export type PlaneLabel = (typeof kPlaneLabels)[number];

export const kPlaneColours: Record<PlaneLabel, number> = {
  wall: 0x4ea1ff,
  floor: 0x3ddc84,
  ceiling: 0xffa31a,
  other: 0xc77dff,
};

export function labelOf(plane: PlaneRecord): PlaneLabel {
  return (kPlaneLabels as readonly string[]).includes(plane.label) ? (plane.label as PlaneLabel) : "other";
}

// Triangles over the outline's vertexes then each hole's: the service's when it sent them, otherwise the polygon
// with its holes triangulated here in the plane's own 2D frame.
export function planeTriangles(plane: PlaneRecord): number[] {
  const count = plane.vertices.length + plane.holes.reduce((sum, hole) => sum + hole.length, 0);
  if (plane.triangles && plane.triangles.length >= 3 && plane.triangles.every((index) => index < count)) {
    return plane.triangles;
  }
  if (plane.vertices.length < 3) return [];
  const normal = new THREE.Vector3(...plane.normal).normalize();
  const reference = Math.abs(normal.z) < 0.9 ? new THREE.Vector3(0, 0, 1) : new THREE.Vector3(1, 0, 0);
  const u = new THREE.Vector3().crossVectors(reference, normal).normalize();
  const v = new THREE.Vector3().crossVectors(normal, u);
  const flat = (ring: number[][]) =>
    ring.map((point) => {
      const p = new THREE.Vector3(...point);
      return new THREE.Vector2(u.dot(p), v.dot(p));
    });
  return THREE.ShapeUtils.triangulateShape(flat(plane.vertices), plane.holes.map(flat)).flat();
}

export interface PlaneCounts {
  shown: number; // plane meshes in the layer (0 while the layer is hidden)
  triangles: number; // triangles of all the planes' fills
  byLabel: Record<PlaneLabel, number>;
}

export class PlanesLayer {
  readonly group = new THREE.Group();
  private planes: PlaneRecord[] = [];
  private triangles = 0;

  constructor(private readonly clippingPlanes: THREE.Plane[]) {
    this.group.visible = false;
    this.group.renderOrder = 1; // after the opaque cloud, so the translucent fill blends over it
  }

  setPlanes(planes: PlaneRecord[]): void {
    this.planes = planes;
    this.triangles = 0;
    for (const child of [...this.group.children]) disposeTree(child);
    this.group.clear();
    for (const plane of planes) {
      const colour = kPlaneColours[labelOf(plane)];
      const rings = [plane.vertices, ...plane.holes];
      const positions = new Float32Array(rings.flat().flat());
      const geometry = new THREE.BufferGeometry();
      geometry.setAttribute("position", new THREE.BufferAttribute(positions, 3));
      const triangles = planeTriangles(plane);
      this.triangles += triangles.length / 3;
      geometry.setIndex(triangles);
      const fill = new THREE.Mesh(
        geometry,
        new THREE.MeshBasicMaterial({
          color: colour,
          transparent: true,
          opacity: 0.5,
          side: THREE.DoubleSide,
          forceSinglePass: true, // a flat polygon needs no back-then-front passes (three.js draws those twice)
          depthWrite: false,
          // Drawn just in front of the surface's own points, so the fill tints them instead of fighting them.
          polygonOffset: true,
          polygonOffsetFactor: -1,
          polygonOffsetUnits: -1,
          clippingPlanes: this.clippingPlanes,
        }),
      );
      fill.name = `plane-${plane.id}`;
      fill.userData = { planeId: plane.id, label: labelOf(plane) };
      this.group.add(fill);
      for (const ring of rings) {
        if (ring.length < 2) continue;
        const outline = new THREE.LineLoop(
          new THREE.BufferGeometry().setFromPoints(ring.map((p) => new THREE.Vector3(...p))),
          new THREE.LineBasicMaterial({ color: colour, clippingPlanes: this.clippingPlanes }),
        );
        this.group.add(outline);
      }
    }
  }

  setVisible(visible: boolean): void {
    this.group.visible = visible;
  }

  counts(): PlaneCounts {
    const byLabel: Record<PlaneLabel, number> = { wall: 0, floor: 0, ceiling: 0, other: 0 };
    for (const plane of this.planes) byLabel[labelOf(plane)] += 1;
    return { shown: this.group.visible ? this.planes.length : 0, triangles: this.triangles, byLabel };
  }
}
