// DecodeThermalShot on a shot built from the input (sizes, angles, quantization, then the pixel data, compressed by
// the harness when the flag says so, with a matching CRC), and the ground-truth pose a simulator would carry.
#include "fuzz_bytes.hpp"
#include "vantage/wire/codec.hpp"
#include "vantage/wire/thermal_shot_codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vantage::fuzz::Bytes bytes(data, size);
  const auto flags = bytes.Take<std::uint8_t>();
  vantage::v1::ThermalShot shot;
  shot.set_encoding(static_cast<vantage::v1::ThermalShot::Encoding>(flags & 3u));
  shot.set_width_px(bytes.Take<std::uint16_t>());
  shot.set_height_px(bytes.Take<std::uint16_t>());
  shot.set_pan_deg(bytes.Take<double>());
  shot.set_tilt_deg(bytes.Take<double>());
  shot.set_time_s(bytes.Take<double>());
  shot.set_quantum_k(bytes.Take<double>());
  shot.set_offset_k(bytes.Take<double>());
  if ((flags & 4u) != 0) {
    vantage::v1::Pose& pose = *shot.mutable_true_pose_in_scanner();
    pose.set_x(bytes.Take<double>());
    pose.set_qw(bytes.Take<double>());
    pose.set_qz(bytes.Take<double>());
  }
  const std::string rest = bytes.Rest();
  shot.set_data((flags & 8u) != 0 ? vantage::fuzz::Compress(rest) : rest);
  shot.set_crc32(vantage::Crc32(shot.data()));
  try {
    vantage::DecodeThermalShot(shot, 1u << 16);
    vantage::TruePoseInScanner(shot);
  } catch (const vantage::CodecError&) {
  }
  return 0;
}
