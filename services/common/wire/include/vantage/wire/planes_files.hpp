#pragma once

#include <string>

#include "vantage/v1/thermal_model.pb.h"

namespace vantage {

// The two files a mission's plane model is delivered as (the thermal-model service's PlaneModel, mission frame).
//
// planes.json, the body of GET /v1/missions/{id}/planes too:
//   {"frame": "mission", "planes": [{"id", "label": "wall"|"floor"|"ceiling"|"other", "confidence",
//    "normal": [x,y,z], "offset_m", "centroid": [x,y,z], "vertices": [[x,y,z], ...], "holes": [[[x,y,z], ...], ...],
//    "triangles": [[a,b,c], ...], "area_m2", "points", "rmse_m"}], "scan_ids": [...], "updated_at"}
// Triangle indices count over `vertices`, then each hole's vertices in order (so a viewer draws the polygon without
// triangulating it); the rest is the schema.
std::string PlanesJson(const v1::PlaneModel& model);

// planes.obj: every plane's polygon as its triangles, one `g` group per label (wall, floor, ceiling, other), with a
// vertex normal per plane so viewers light each face as the scanners saw it. Planes without triangles are skipped.
std::string PlanesObj(const v1::PlaneModel& model);

// "wall", "floor", "ceiling", "other" ("other" for UNSPECIFIED too).
std::string PlaneLabelWord(v1::PlaneLabel label);

}  // namespace vantage
