#include "vantage/wire/thermal_shot_codec.hpp"

#include <cmath>
#include <string>

#include "vantage/wire/pose_conversion.hpp"
#include "zstd_frame.hpp"

namespace vantage {
namespace {

void CheckFinite(double value, const char* name) {
  if (!std::isfinite(value)) throw CodecError(std::string("thermal shot has a NaN or infinite ") + name);
}

void CheckAngles(double pan_deg, double tilt_deg, double time_s) {
  CheckFinite(pan_deg, "pan_deg");
  CheckFinite(tilt_deg, "tilt_deg");
  CheckFinite(time_s, "time_s");
  if (std::abs(tilt_deg) > 90.0)
    throw CodecError("thermal shot tilt_deg " + std::to_string(tilt_deg) + " is outside [-90, 90]");
  if (time_s < 0.0) throw CodecError("thermal shot time_s " + std::to_string(time_s) + " is negative");
}

}  // namespace

v1::ThermalShot EncodeThermalShot(const thermal_model::ThermalShot& shot,
                                  const std::optional<Eigen::Isometry3d>& true_pose_in_scanner,
                                  const ThermalShotCodecSettings& settings) {
  if (shot.width_px <= 0 || shot.height_px <= 0 || shot.width_px > 65535 || shot.height_px > 65535)
    throw CodecError("thermal shot size " + std::to_string(shot.width_px) + " x " + std::to_string(shot.height_px) +
                     " is not within 1..65535 each way");
  const std::size_t pixels = static_cast<std::size_t>(shot.width_px) * static_cast<std::size_t>(shot.height_px);
  if (shot.kelvin.size() != pixels)
    throw CodecError("thermal shot has " + std::to_string(shot.kelvin.size()) + " pixels for a " +
                     std::to_string(shot.width_px) + " x " + std::to_string(shot.height_px) + " image");
  if (!(settings.quantum_k > 0.0) || !std::isfinite(settings.quantum_k) || !std::isfinite(settings.offset_k))
    throw CodecError("thermal shot codec needs a positive, finite quantum_k and a finite offset_k");
  CheckAngles(shot.pan_deg, shot.tilt_deg, shot.time_s);

  std::string raw(2 * pixels, '\0');
  for (std::size_t i = 0; i < pixels; ++i) {
    const double steps = std::round((static_cast<double>(shot.kelvin[i]) - settings.offset_k) / settings.quantum_k);
    if (!std::isfinite(steps)) throw CodecError("thermal shot pixel " + std::to_string(i) + " is NaN or infinite");
    if (steps < 0.0 || steps > 65535.0)
      throw CodecError("thermal shot pixel " + std::to_string(i) + " (" + std::to_string(shot.kelvin[i]) +
                       " K) is outside what the encoding holds");
    const auto value = static_cast<std::uint16_t>(steps);
    raw[2 * i] = static_cast<char>(value & 0xffu);
    raw[2 * i + 1] = static_cast<char>(value >> 8);
  }

  v1::ThermalShot encoded;
  encoded.set_encoding(v1::ThermalShot::ENCODING_UINT16_ZSTD);
  encoded.set_width_px(static_cast<std::uint32_t>(shot.width_px));
  encoded.set_height_px(static_cast<std::uint32_t>(shot.height_px));
  encoded.set_pan_deg(shot.pan_deg);
  encoded.set_tilt_deg(shot.tilt_deg);
  encoded.set_time_s(shot.time_s);
  encoded.set_quantum_k(settings.quantum_k);
  encoded.set_offset_k(settings.offset_k);
  encoded.set_data(CompressFrame(raw, settings.zstd_level, "thermal shot"));
  encoded.set_crc32(Crc32(encoded.data()));
  if (true_pose_in_scanner) *encoded.mutable_true_pose_in_scanner() = ToProto(*true_pose_in_scanner, "scanner");
  return encoded;
}

thermal_model::ThermalShot DecodeThermalShot(const v1::ThermalShot& encoded, std::uint64_t max_pixels) {
  if (encoded.encoding() != v1::ThermalShot::ENCODING_UINT16_ZSTD)
    throw CodecError("unknown thermal shot encoding " + std::to_string(static_cast<int>(encoded.encoding())));
  const std::uint64_t width = encoded.width_px(), height = encoded.height_px();
  if (width == 0 || height == 0 || width > 65535 || height > 65535)
    throw CodecError("thermal shot size " + std::to_string(width) + " x " + std::to_string(height) +
                     " is not within 1..65535 each way");
  const std::uint64_t pixels = width * height;
  if (pixels > max_pixels)
    throw CodecError("thermal shot has " + std::to_string(pixels) + " pixels, more than the limit of " +
                     std::to_string(max_pixels));
  const double quantum_k = encoded.quantum_k(), offset_k = encoded.offset_k();
  if (!(quantum_k > 0.0) || !std::isfinite(quantum_k)) throw CodecError("thermal shot has no valid quantum_k");
  CheckFinite(offset_k, "offset_k");
  CheckAngles(encoded.pan_deg(), encoded.tilt_deg(), encoded.time_s());
  if (Crc32(encoded.data()) != encoded.crc32())
    throw CodecError("thermal shot CRC mismatch: the data is truncated or corrupt");
  if (encoded.has_true_pose_in_scanner()) TruePoseInScanner(encoded);

  const std::string raw = DecompressFrame(encoded.data(), static_cast<std::size_t>(2 * pixels), "thermal shot");
  thermal_model::ThermalShot shot;
  shot.width_px = static_cast<int>(width);
  shot.height_px = static_cast<int>(height);
  shot.pan_deg = encoded.pan_deg();
  shot.tilt_deg = encoded.tilt_deg();
  shot.time_s = encoded.time_s();
  shot.kelvin.resize(static_cast<std::size_t>(pixels));
  const auto* bytes = reinterpret_cast<const unsigned char*>(raw.data());
  for (std::size_t i = 0; i < shot.kelvin.size(); ++i) {
    const unsigned value = static_cast<unsigned>(bytes[2 * i]) | (static_cast<unsigned>(bytes[2 * i + 1]) << 8);
    shot.kelvin[i] = static_cast<float>(offset_k + quantum_k * static_cast<double>(value));
    if (!std::isfinite(shot.kelvin[i]))
      throw CodecError("thermal shot pixel " + std::to_string(i) + " decodes to infinity");
  }
  return shot;
}

std::optional<Eigen::Isometry3d> TruePoseInScanner(const v1::ThermalShot& encoded) {
  if (!encoded.has_true_pose_in_scanner()) return std::nullopt;
  const v1::Pose& pose = encoded.true_pose_in_scanner();
  for (const double value : {pose.x(), pose.y(), pose.z(), pose.qw(), pose.qx(), pose.qy(), pose.qz()})
    CheckFinite(value, "true_pose_in_scanner");
  const double norm =
      std::sqrt(pose.qw() * pose.qw() + pose.qx() * pose.qx() + pose.qy() * pose.qy() + pose.qz() * pose.qz());
  if (std::abs(norm - 1.0) > 1e-6) throw CodecError("thermal shot true_pose_in_scanner has no unit quaternion");
  return ToIsometry(pose);
}

}  // namespace vantage
