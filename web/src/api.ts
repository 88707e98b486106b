// The mission service's REST API (/v1), with the operator's bearer token. Bodies are the gRPC messages as JSON
// (proto field names; 64-bit integers arrive as strings).

export interface Pose {
  x: number;
  y: number;
  z: number;
  qw: number;
  qx: number;
  qy: number;
  qz: number;
}
export interface Pose2D {
  x: number;
  y: number;
  yaw_rad: number;
}
export interface Robot {
  robot_id: string;
  name: string;
  last_seen_at: string;
  status: string;
}
export interface Mission {
  mission_id: string;
  robot_id: string;
  name: string;
  state: string;
  phase: string;
  scans_stored: number;
  scans_registered: number;
  stop_reason: string;
  created_at: string;
  updated_at: string;
  settings: { planner?: { max_scans?: number; stop_unknown_voxels?: number } };
}
export interface RegistrationQuality {
  fitness: number;
  inlier_rmse_m: number;
  overlap: number;
  passed: boolean;
  reason: string;
  time_s: number;
}
export interface ScanRecord {
  header: { scan_id: string; sequence: number; point_count: string };
  complete: boolean;
  registered: boolean;
  estimated_pose?: Pose;
  quality?: RegistrationQuality;
}
export interface Candidate {
  x: number;
  y: number;
  gain: number;
  score: number;
}
export interface Plan {
  after_scan: number;
  phase: string;
  stop: boolean;
  stop_reason: string;
  next_pose?: Pose2D;
  scanner_height_m: number;
  path: Pose2D[];
  gain: number;
  unknown_voxels: string;
  top_candidates: Candidate[];
  planning_time_s: number;
  path_length_m: number;
}
export interface Plans {
  latest: Plan | null;
  latest_kind: string | null;
  history: Plan[];
}

// One plane of the building model (GET /v1/missions/{id}/planes), in the mission frame.
export interface PlaneRecord {
  id: number;
  label: string; // "wall", "floor", "ceiling", "other"
  confidence: number;
  normal: [number, number, number];
  offset_m: number;
  centroid: [number, number, number];
  vertices: number[][]; // the outer ring
  holes: number[][][];
  triangles?: number[]; // flat index list over vertices then each hole's vertices, three per triangle
  area_m2: number;
  points: number;
  rmse_m: number;
}
export interface Planes {
  frame: string;
  planes: PlaneRecord[];
}

export class ApiError extends Error {
  constructor(
    readonly status: number,
    readonly code: string,
    message: string,
  ) {
    super(message);
  }
}

export class Api {
  constructor(private readonly token: string) {}

  headers(): HeadersInit {
    return { Authorization: `Bearer ${this.token}` };
  }

  async request(path: string, init: RequestInit = {}): Promise<Response> {
    const response = await fetch(path, { ...init, headers: { ...this.headers(), ...(init.headers ?? {}) } });
    if (!response.ok) {
      let code = "UNKNOWN";
      let message = response.statusText;
      try {
        const body = (await response.json()) as { error?: { code?: string; message?: string } };
        code = body.error?.code ?? code;
        message = body.error?.message ?? message;
      } catch {
        // not a JSON error body; keep the status text
      }
      throw new ApiError(response.status, code, message);
    }
    return response;
  }

  async json<T>(path: string): Promise<T> {
    return (await (await this.request(path)).json()) as T;
  }

  robots(): Promise<{ robots: Robot[] }> {
    return this.json("/v1/robots");
  }
  missions(): Promise<{ missions: Mission[] }> {
    return this.json("/v1/missions");
  }
  mission(id: string): Promise<Mission> {
    return this.json(`/v1/missions/${encodeURIComponent(id)}`);
  }
  scans(id: string): Promise<{ scans: ScanRecord[] }> {
    return this.json(`/v1/missions/${encodeURIComponent(id)}/scans`);
  }
  plans(id: string): Promise<Plans> {
    return this.json(`/v1/missions/${encodeURIComponent(id)}/plans`);
  }
  planes(id: string): Promise<Planes> {
    return this.json(`/v1/missions/${encodeURIComponent(id)}/planes`);
  }
  async map(id: string, maxPoints: number): Promise<ArrayBuffer> {
    const response = await this.request(`/v1/missions/${encodeURIComponent(id)}/map?max_points=${maxPoints}`);
    return response.arrayBuffer();
  }
  async thermal(id: string): Promise<ArrayBuffer> {
    const response = await this.request(`/v1/missions/${encodeURIComponent(id)}/thermal`);
    return response.arrayBuffer();
  }
  async abort(id: string): Promise<Mission> {
    const response = await this.request(`/v1/missions/${encodeURIComponent(id)}/abort`, { method: "POST" });
    return (await response.json()) as Mission;
  }
}
