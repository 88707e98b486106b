#include "mission/lib/mission_settings.hpp"

#include <array>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>
#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>

#include "vantage/geometry/settings_check.hpp"
#include "vantage/geometry/sweep_size.hpp"
#include "vantage/v1/enum_words.hpp"
#include "vantage/wire/codec.hpp"

namespace vantage::mission {
namespace {

// The REST fields spelt as words, each with its enum's words and names.
struct WordField {
  std::string_view field;
  std::optional<std::string> (*name_of)(std::string_view word);  // none for an unknown word
  std::string (*word_of)(int number);
  std::string (*words)();
  const google::protobuf::EnumDescriptor* (*descriptor)();
};

template <typename Enum>
std::string WordOf(int number) {
  return v1::EnumWord(static_cast<Enum>(number)).value_or("");
}

template <typename Enum>
std::optional<std::string> NameOf(std::string_view word) {
  const std::optional<Enum> value = v1::EnumFromWord<Enum>(word);
  if (!value) return std::nullopt;
  return google::protobuf::GetEnumDescriptor<Enum>()->FindValueByNumber(static_cast<int>(*value))->name();
}

const std::array<WordField, 2> kWordFields = {
    WordField{"planner_strategy", &NameOf<v1::PlannerStrategy>, &WordOf<v1::PlannerStrategy>,
              &v1::EnumWords<v1::PlannerStrategy>, &google::protobuf::GetEnumDescriptor<v1::PlannerStrategy>},
    WordField{"registration_method", &NameOf<v1::RegistrationMethod>, &WordOf<v1::RegistrationMethod>,
              &v1::EnumWords<v1::RegistrationMethod>, &google::protobuf::GetEnumDescriptor<v1::RegistrationMethod>},
};

void WordsToNames(google::protobuf::Value& value) {
  if (value.has_list_value()) {
    for (google::protobuf::Value& item : *value.mutable_list_value()->mutable_values()) WordsToNames(item);
  }
  if (!value.has_struct_value()) return;
  for (auto& field : *value.mutable_struct_value()->mutable_fields()) {
    const std::string& key = field.first;
    google::protobuf::Value& field_value = field.second;
    for (const WordField& word_field : kWordFields) {
      if (key != word_field.field || !field_value.has_string_value()) continue;
      const std::optional<std::string> name = word_field.name_of(field_value.string_value());
      if (!name) {
        throw std::invalid_argument(
            fmt::format("unknown {} '{}' (known: {})", key, field_value.string_value(), word_field.words()));
      }
      field_value.set_string_value(*name);
    }
    WordsToNames(field_value);
  }
}

template <typename T>
T OrDefault(T value, T fallback) {
  return value == T{} ? fallback : value;
}

}  // namespace

v1::MissionSettings WithDefaults(const v1::MissionSettings& settings, const MissionDefaults& defaults) {
  v1::MissionSettings out = settings;
  v1::PlannerSettings& planner = *out.mutable_planner();
  planner.set_resolution_m(OrDefault(planner.resolution_m(), defaults.resolution_m));
  // A field of view of exactly 0..0 is meaningless, so an unset pair takes the default pair.
  if (planner.fov_min_deg() == 0.0 && planner.fov_max_deg() == 0.0) {
    planner.set_fov_min_deg(defaults.fov_min_deg);
    planner.set_fov_max_deg(defaults.fov_max_deg);
  }
  planner.set_lambda_per_m(OrDefault(planner.lambda_per_m(), defaults.lambda_per_m));
  planner.set_stop_unknown_voxels(OrDefault(planner.stop_unknown_voxels(), defaults.stop_unknown_voxels));
  planner.set_max_scans(OrDefault(planner.max_scans(), defaults.max_scans));
  out.set_scanner_height_m(OrDefault(out.scanner_height_m(), defaults.scanner_height_m));
  out.set_horizontal_step_deg(OrDefault(out.horizontal_step_deg(), defaults.horizontal_step_deg));
  out.set_vertical_step_deg(OrDefault(out.vertical_step_deg(), defaults.vertical_step_deg));
  return out;
}

std::optional<std::string> MissionDefaults::Validate() const {
  SettingsCheck check;
  check.Range("resolution_m", resolution_m, 0.02, 2.0, "m")
      .Range("mep_resolution_m", mep_resolution_m, 0.02, 2.0, "m")
      .Range("fov_min_deg", fov_min_deg, -90.0, 90.0, "deg")
      .Range("fov_max_deg", fov_max_deg, -90.0, 90.0, "deg")
      .Require(fov_min_deg < fov_max_deg, "fov_min_deg must be below fov_max_deg")
      .Range("mep_fov_min_deg", mep_fov_min_deg, -90.0, 90.0, "deg")
      .Range("mep_fov_max_deg", mep_fov_max_deg, -90.0, 90.0, "deg")
      .Require(mep_fov_min_deg < mep_fov_max_deg, "mep_fov_min_deg must be below mep_fov_max_deg")
      .Range("lambda_per_m", lambda_per_m, 0.0, 10.0, "per m")
      .Count("stop_unknown_voxels", stop_unknown_voxels, 0, 100'000'000, "voxels")
      .Count("max_scans", max_scans, 1, 10'000, "scans")
      .Above("scanner_height_m", scanner_height_m, 0.0, 10.0, "m")
      .Above("horizontal_step_deg", horizontal_step_deg, 0.0, 10.0, "deg")
      .Above("vertical_step_deg", vertical_step_deg, 0.0, 10.0, "deg")
      .Range("min_range_m", min_range_m, 0.0, 1000.0, "m")
      .Above("max_range_m", max_range_m, 0.0, 1000.0, "m")
      .Require(min_range_m < max_range_m, "min_range_m must be below max_range_m");
  return check.error();
}

std::optional<std::string> Validate(const v1::MissionSettings& settings, const MissionDefaults& defaults) {
  const v1::PlannerSettings& planner = settings.planner();
  SettingsCheck check;
  // The planner's checks (vantage-nbv refuses the same), on what the mission would send it.
  check.Range("planner.resolution_m", planner.resolution_m(), 0.02, 2.0, "m")
      .Range("planner.fov_min_deg", planner.fov_min_deg(), -90.0, 90.0, "deg")
      .Range("planner.fov_max_deg", planner.fov_max_deg(), -90.0, 90.0, "deg")
      .Require(planner.fov_min_deg() < planner.fov_max_deg(),
               "the field of view must satisfy -90 <= planner.fov_min_deg < planner.fov_max_deg <= 90 deg")
      .Range("planner.lambda_per_m", planner.lambda_per_m(), 0.0, 10.0, "per m")
      .Count("planner.stop_unknown_voxels", planner.stop_unknown_voxels(), 0, 100'000'000, "voxels")
      .Count("planner.max_scans", planner.max_scans(), 1, 10'000, "scans")
      .Above("scanner_height_m", settings.scanner_height_m(), 0.0, 10.0, "m")
      .Above("horizontal_step_deg", settings.horizontal_step_deg(), 0.0, 10.0, "deg")
      .Above("vertical_step_deg", settings.vertical_step_deg(), 0.0, 10.0, "deg")
      .Require(v1::EnumWord(settings.planner_strategy()).has_value(),
               fmt::format("unknown planner_strategy {} (known: {})", static_cast<int>(settings.planner_strategy()),
                           v1::EnumWords<v1::PlannerStrategy>()))
      .Require(v1::EnumWord(settings.registration_method()).has_value(),
               fmt::format("unknown registration_method {} (known: {})",
                           static_cast<int>(settings.registration_method()), v1::EnumWords<v1::RegistrationMethod>()));
  if (check.error()) return check.error();
  for (const v1::Phase phase : {v1::PHASE_STRUCTURAL, v1::PHASE_MEP}) {
    const v1::ScannerSettings scanner = ScannerSettingsFor(settings, phase, defaults);
    const double directions = SweepDirectionCount(scanner.horizontal_step_deg(), scanner.vertical_step_deg(),
                                                  scanner.fov_min_deg(), scanner.fov_max_deg());
    if (directions > static_cast<double>(kMaxScanPoints)) {
      return fmt::format(
          "horizontal_step_deg {} and vertical_step_deg {} sweep {:.0f} directions over the {} phase's field of view "
          "({} to {} deg), more than the {} points a scan may have",
          scanner.horizontal_step_deg(), scanner.vertical_step_deg(), directions, v1::EnumWord(phase).value_or("?"),
          scanner.fov_min_deg(), scanner.fov_max_deg(), kMaxScanPoints);
    }
  }
  return std::nullopt;
}

std::string EnumNamesFromRestWords(const std::string& json) {
  google::protobuf::Value body;
  if (!google::protobuf::util::JsonStringToMessage(json, &body).ok()) return json;
  WordsToNames(body);
  std::string named;
  if (!google::protobuf::util::MessageToJsonString(body, &named).ok()) return json;
  return named;
}

std::string RestWordsFromEnumNames(std::string json) {
  for (const WordField& word_field : kWordFields) {
    const google::protobuf::EnumDescriptor* descriptor = word_field.descriptor();
    for (int i = 0; i < descriptor->value_count(); ++i) {
      const google::protobuf::EnumValueDescriptor* value = descriptor->value(i);
      const std::string from = fmt::format("\"{}\":\"{}\"", word_field.field, value->name());
      const std::string to = fmt::format("\"{}\":\"{}\"", word_field.field, word_field.word_of(value->number()));
      for (std::size_t at = json.find(from); at != std::string::npos; at = json.find(from, at + to.size())) {
        json.replace(at, from.size(), to);
      }
    }
  }
  return json;
}

v1::PlannerSettings PlannerSettingsFor(const v1::MissionSettings& settings, v1::Phase phase,
                                       const MissionDefaults& defaults) {
  v1::PlannerSettings planner = WithDefaults(settings, defaults).planner();
  if (phase == v1::PHASE_MEP) {
    planner.set_resolution_m(defaults.mep_resolution_m);
    planner.set_fov_min_deg(defaults.mep_fov_min_deg);
    planner.set_fov_max_deg(defaults.mep_fov_max_deg);
  }
  return planner;
}

v1::ScannerSettings ScannerSettingsFor(const v1::MissionSettings& settings, v1::Phase phase,
                                       const MissionDefaults& defaults) {
  const v1::MissionSettings complete = WithDefaults(settings, defaults);
  const v1::PlannerSettings planner = PlannerSettingsFor(complete, phase, defaults);
  v1::ScannerSettings scanner;
  scanner.set_horizontal_step_deg(complete.horizontal_step_deg());
  scanner.set_vertical_step_deg(complete.vertical_step_deg());
  scanner.set_fov_min_deg(planner.fov_min_deg());
  scanner.set_fov_max_deg(planner.fov_max_deg());
  scanner.set_min_range_m(defaults.min_range_m);
  scanner.set_max_range_m(defaults.max_range_m);
  scanner.set_scanner_height_m(complete.scanner_height_m());
  return scanner;
}

}  // namespace vantage::mission
