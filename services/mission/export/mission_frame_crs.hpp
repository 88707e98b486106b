#pragma once

namespace vantage::mission {

// The mission frame has no georeference: exports describe it as a local (engineering) coordinate system in metres,
// OGC WKT1 (LAS 1.4's WKT record; E57's coordinateMetadata). A site with a survey control network passes its own.
inline constexpr const char* kMissionFrameWkt =
    "LOCAL_CS[\"Vantage mission frame\",LOCAL_DATUM[\"Vantage mission origin\",0],"
    "UNIT[\"metre\",1,AUTHORITY[\"EPSG\",\"9001\"]],AXIS[\"X\",OTHER],AXIS[\"Y\",OTHER],AXIS[\"Z\",UP]]";

}  // namespace vantage::mission
