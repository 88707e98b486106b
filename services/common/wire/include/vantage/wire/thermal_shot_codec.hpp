#pragma once

#include <cstdint>
#include <optional>

#include <Eigen/Geometry>

#include "vantage/thermal_model/thermal_shot.hpp"
#include "vantage/v1/scan.pb.h"
#include "vantage/wire/codec.hpp"

namespace vantage {

// A shot's pixels as uint16 steps of quantum_k above offset_k: 0.01 K steps cover 0–655.35 K, a tenth of the
// FLIR A65's noise (≈ 0.05 K NETD is finer, but the simulated and real images carry ≥ 0.1 K of noise).
struct ThermalShotCodecSettings {
  double quantum_k = 0.01;
  double offset_k = 0.0;
  int zstd_level = 3;
};

// The largest image a decoder accepts unless told otherwise (a 1280 × 1024 camera is 1.3 Mpx).
inline constexpr std::uint64_t kMaxThermalShotPixels = 4096ull * 4096ull;

// Encodes a shot; throws CodecError for a size that does not match its pixels, a NaN or infinite value, or a
// temperature outside what the quantization can hold. `true_pose_in_scanner` is the simulator's ground truth.
v1::ThermalShot EncodeThermalShot(const thermal_model::ThermalShot& shot,
                                  const std::optional<Eigen::Isometry3d>& true_pose_in_scanner = std::nullopt,
                                  const ThermalShotCodecSettings& settings = {});

// Decodes and validates everything: known encoding, sizes (checked against the zstd frame's declared size before any
// pixel buffer is allocated), CRC, finite pan / tilt / time, tilt within ±90°, time ≥ 0, a positive quantum.
// Throws CodecError naming the problem.
thermal_model::ThermalShot DecodeThermalShot(const v1::ThermalShot& encoded,
                                             std::uint64_t max_pixels = kMaxThermalShotPixels);

// The simulator's ground truth carried by a shot, if any; throws CodecError for a non-finite or non-unit pose.
std::optional<Eigen::Isometry3d> TruePoseInScanner(const v1::ThermalShot& encoded);

}  // namespace vantage
