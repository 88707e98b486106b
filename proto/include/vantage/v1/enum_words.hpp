#pragma once

#include <cctype>
#include <optional>
#include <string>
#include <string_view>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/generated_enum_reflection.h>

namespace vantage::v1 {

// People (the REST API, vantage-ctl, logs) name a value of a proto enum by the lowercase word after the enum's prefix:
// "bimbot" for PLANNER_STRATEGY_BIMBOT, "ndt" for REGISTRATION_METHOD_NDT. The prefix is the UNSPECIFIED value's.
namespace enum_words_detail {

template <typename Enum>
std::string PrefixOf() {
  const std::string unspecified = google::protobuf::GetEnumDescriptor<Enum>()->FindValueByNumber(0)->name();
  return unspecified.substr(0, unspecified.size() - std::string_view("UNSPECIFIED").size());
}

}  // namespace enum_words_detail

// "" for the UNSPECIFIED value (the default); none for a number this build does not know.
template <typename Enum>
std::optional<std::string> EnumWord(Enum value) {
  const google::protobuf::EnumValueDescriptor* found =
      google::protobuf::GetEnumDescriptor<Enum>()->FindValueByNumber(static_cast<int>(value));
  if (found == nullptr) return std::nullopt;
  if (found->number() == 0) return std::string();
  std::string word = found->name().substr(enum_words_detail::PrefixOf<Enum>().size());
  for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return word;
}

// The value a word names, in any case; "" is the UNSPECIFIED value. The full value name is accepted too.
template <typename Enum>
std::optional<Enum> EnumFromWord(std::string_view word) {
  std::string name;
  for (char c : word) name.push_back(static_cast<char>(std::toupper(static_cast<unsigned char>(c))));
  const google::protobuf::EnumDescriptor* descriptor = google::protobuf::GetEnumDescriptor<Enum>();
  if (name.empty()) return static_cast<Enum>(0);
  const google::protobuf::EnumValueDescriptor* found = descriptor->FindValueByName(name);
  if (found == nullptr || found->number() == 0) {
    found = descriptor->FindValueByName(enum_words_detail::PrefixOf<Enum>() + name);
  }
  if (found == nullptr || found->number() == 0) return std::nullopt;
  return static_cast<Enum>(found->number());
}

// "vantage, bimbot, random": the words of every value but UNSPECIFIED, for messages that say what is known.
template <typename Enum>
std::string EnumWords() {
  const google::protobuf::EnumDescriptor* descriptor = google::protobuf::GetEnumDescriptor<Enum>();
  std::string words;
  for (int i = 0; i < descriptor->value_count(); ++i) {
    if (descriptor->value(i)->number() == 0) continue;
    if (!words.empty()) words += ", ";
    words += *EnumWord(static_cast<Enum>(descriptor->value(i)->number()));
  }
  return words;
}

}  // namespace vantage::v1
