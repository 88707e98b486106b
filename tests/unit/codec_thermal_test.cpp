#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "vantage/wire/thermal_shot_codec.hpp"

namespace vantage {
namespace {

thermal_model::ThermalShot Gradient(int width, int height) {
  thermal_model::ThermalShot shot;
  shot.width_px = width;
  shot.height_px = height;
  shot.pan_deg = 72.0;
  shot.tilt_deg = -10.0;
  shot.time_s = 3.25;
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) shot.kelvin.push_back(static_cast<float>(273.15 + 0.037 * u - 0.051 * v));
  return shot;
}

std::string DecodeError(const v1::ThermalShot& encoded) {
  try {
    DecodeThermalShot(encoded);
  } catch (const CodecError& error) {
    return error.what();
  }
  return "";
}

TEST(ThermalShotCodec, RoundTripWithinHalfAQuantum) {
  const thermal_model::ThermalShot shot = Gradient(64, 48);
  const v1::ThermalShot encoded = EncodeThermalShot(shot);
  const thermal_model::ThermalShot decoded = DecodeThermalShot(encoded);
  ASSERT_EQ(decoded.width_px, 64);
  ASSERT_EQ(decoded.height_px, 48);
  EXPECT_EQ(decoded.pan_deg, 72.0);
  EXPECT_EQ(decoded.tilt_deg, -10.0);
  EXPECT_EQ(decoded.time_s, 3.25);
  ASSERT_EQ(decoded.kelvin.size(), shot.kelvin.size());
  for (std::size_t i = 0; i < shot.kelvin.size(); ++i) EXPECT_NEAR(decoded.kelvin[i], shot.kelvin[i], 0.005 + 1e-4);
  EXPECT_FALSE(TruePoseInScanner(encoded).has_value());
  // A smooth image compresses well below the raw 2 bytes per pixel.
  EXPECT_LT(encoded.data().size(), shot.kelvin.size());
}

TEST(ThermalShotCodec, CarriesTheSimulatorsTruePose) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, 0.3, 1.0).normalized()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(0.01, -0.12, 0.10);
  const auto decoded = TruePoseInScanner(EncodeThermalShot(Gradient(4, 3), pose));
  ASSERT_TRUE(decoded.has_value());
  EXPECT_TRUE(decoded->isApprox(pose, 1e-12));
}

TEST(ThermalShotCodec, EncoderRefusesWhatItCannotHold) {
  thermal_model::ThermalShot shot = Gradient(4, 3);
  shot.kelvin.pop_back();
  EXPECT_THROW(EncodeThermalShot(shot), CodecError);
  shot = Gradient(4, 3);
  shot.kelvin[5] = std::nanf("");
  EXPECT_THROW(EncodeThermalShot(shot), CodecError);
  shot = Gradient(4, 3);
  shot.kelvin[2] = 700.0f;  // above 655.35 K
  EXPECT_THROW(EncodeThermalShot(shot), CodecError);
  shot = Gradient(4, 3);
  shot.tilt_deg = 91.0;
  EXPECT_THROW(EncodeThermalShot(shot), CodecError);
}

TEST(ThermalShotCodec, DecoderNamesEachProblem) {
  const v1::ThermalShot good = EncodeThermalShot(Gradient(32, 24));

  v1::ThermalShot bad = good;
  bad.set_encoding(v1::ThermalShot::ENCODING_UNSPECIFIED);
  EXPECT_NE(DecodeError(bad).find("encoding"), std::string::npos);

  bad = good;
  bad.set_width_px(0);
  EXPECT_NE(DecodeError(bad).find("size"), std::string::npos);

  bad = good;
  bad.set_width_px(65535);
  bad.set_height_px(65535);  // 4.3 Gpx: refused before anything is allocated
  EXPECT_NE(DecodeError(bad).find("limit"), std::string::npos);

  bad = good;
  bad.set_width_px(33);  // the frame declares 32 × 24 × 2 bytes
  EXPECT_NE(DecodeError(bad).find("needs"), std::string::npos);

  bad = good;
  bad.mutable_data()->resize(bad.data().size() / 2);
  EXPECT_NE(DecodeError(bad).find("CRC"), std::string::npos);

  bad = good;
  bad.mutable_data()->resize(bad.data().size() / 2);
  bad.set_crc32(Crc32(bad.data()));
  EXPECT_NE(DecodeError(bad).find("corrupt"), std::string::npos);

  bad = good;
  bad.set_quantum_k(0.0);
  EXPECT_NE(DecodeError(bad).find("quantum_k"), std::string::npos);

  bad = good;
  bad.set_pan_deg(std::nan(""));
  EXPECT_NE(DecodeError(bad).find("pan_deg"), std::string::npos);

  bad = good;
  bad.set_time_s(-1.0);
  EXPECT_NE(DecodeError(bad).find("negative"), std::string::npos);

  bad = good;
  bad.mutable_true_pose_in_scanner()->set_qw(2.0);
  EXPECT_NE(DecodeError(bad).find("quaternion"), std::string::npos);

  EXPECT_EQ(DecodeError(good), "");
}

}  // namespace
}  // namespace vantage
