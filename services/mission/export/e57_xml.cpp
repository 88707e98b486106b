#include "mission/export/e57_xml.hpp"

#include <cstdio>
#include <limits>
#include <sstream>

namespace vantage::mission {
namespace {

// 17 significant digits: a double survives the trip through text unchanged.
std::string Number(double value) {
  char text[40];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}

std::string Escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string Text(const std::string& tag, const std::string& value) {
  return "<" + tag + " type=\"String\">" + Escaped(value) + "</" + tag + ">";
}

std::string Float(const std::string& tag, double value) {
  return "<" + tag + " type=\"Float\">" + Number(value) + "</" + tag + ">";
}

void PutPose(std::ostringstream& xml, const Eigen::Isometry3d& pose) {
  Eigen::Quaterniond rotation(pose.linear());
  rotation.normalize();
  if (rotation.w() < 0.0) rotation.coeffs() = -rotation.coeffs();  // one of the two equal quaternions, w >= 0
  const Eigen::Vector3d translation = pose.translation();
  xml << "<pose type=\"Structure\"><rotation type=\"Structure\">" << Float("w", rotation.w())
      << Float("x", rotation.x()) << Float("y", rotation.y()) << Float("z", rotation.z())
      << "</rotation><translation type=\"Structure\">" << Float("x", translation.x()) << Float("y", translation.y())
      << Float("z", translation.z()) << "</translation></pose>";
}

void PutBounds(std::ostringstream& xml, const std::vector<Eigen::Vector3d>& points) {
  if (points.empty()) return;
  Eigen::Vector3d min = points.front();
  Eigen::Vector3d max = points.front();
  for (const Eigen::Vector3d& point : points) {
    min = min.cwiseMin(point);
    max = max.cwiseMax(point);
  }
  xml << "<cartesianBounds type=\"Structure\">" << Float("xMinimum", min.x()) << Float("xMaximum", max.x())
      << Float("yMinimum", min.y()) << Float("yMaximum", max.y()) << Float("zMinimum", min.z())
      << Float("zMaximum", max.z()) << "</cartesianBounds>";
}

void PutScan(std::ostringstream& xml, std::size_t index, const SurveyScan& scan, const E57ScanSection& section,
             const E57Settings& settings) {
  xml << "<vectorChild type=\"Structure\">" << Text("guid", settings.file_guid + "/scan/" + std::to_string(index))
      << Text("name", scan.name);
  PutPose(xml, scan.pose_in_mission);
  PutBounds(xml, scan.points_in_scan);
  if (section.with_intensity) {
    xml << "<intensityLimits type=\"Structure\">" << Float("intensityMinimum", section.intensity_min)
        << Float("intensityMaximum", section.intensity_max) << "</intensityLimits>";
  }
  xml << "<points type=\"CompressedVector\" fileOffset=\"" << section.physical_offset << "\" recordCount=\""
      << section.record_count << "\"><prototype type=\"Structure\">"
      << "<cartesianX type=\"Float\" precision=\"double\"/>"
      << "<cartesianY type=\"Float\" precision=\"double\"/>"
      << "<cartesianZ type=\"Float\" precision=\"double\"/>";
  if (section.with_intensity) {
    xml << "<intensity type=\"Float\" precision=\"single\" minimum=\"" << Number(section.intensity_min)
        << "\" maximum=\"" << Number(section.intensity_max) << "\"/>";
  }
  if (section.with_temperature) xml << "<vantage:temperature type=\"Float\" precision=\"single\"/>";
  xml << "</prototype><codecs type=\"Vector\" allowHeterogeneousChildren=\"1\"/></points></vectorChild>";
}

}  // namespace

std::string E57Xml(const std::vector<SurveyScan>& scans, const std::vector<E57ScanSection>& sections,
                   const E57Settings& settings) {
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<e57Root type=\"Structure\" xmlns=\"http://www.astm.org/COMMIT/E57/2010-e57-v1.0\" xmlns:vantage=\""
      << kVantageE57Namespace << "\">" << Text("formatName", "ASTM E57 3D Imaging Data File")
      << Text("guid", settings.file_guid) << "<versionMajor type=\"Integer\">1</versionMajor>"
      << "<versionMinor type=\"Integer\">0</versionMinor>" << Text("e57LibraryVersion", "Vantage export")
      << Text("coordinateMetadata", settings.coordinate_metadata) << "<creationDateTime type=\"Structure\">"
      << Float("dateTimeValue", settings.creation_gps_time_s)
      << "<isAtomicClockReferenced type=\"Integer\">0</isAtomicClockReferenced></creationDateTime>"
      << "<data3D type=\"Vector\" allowHeterogeneousChildren=\"1\">";
  for (std::size_t index = 0; index < scans.size(); ++index)
    PutScan(xml, index, scans[index], sections[index], settings);
  xml << "</data3D><images2D type=\"Vector\" allowHeterogeneousChildren=\"1\"/></e57Root>\n";
  return xml.str();
}

}  // namespace vantage::mission
