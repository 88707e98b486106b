#pragma once

#include <stdexcept>
#include <string>

#include <google/protobuf/message.h>
#include <google/protobuf/util/json_util.h>

namespace vantage::mission {

// Poses, settings, quality figures and plans live in jsonb columns: readable with psql, and still exact, since
// protobuf prints doubles with round-trip precision.
inline std::string ToJson(const google::protobuf::Message& message) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  std::string json;
  const auto status = google::protobuf::util::MessageToJsonString(message, &json, options);
  if (!status.ok()) throw std::runtime_error("cannot print " + message.GetTypeName() + " as JSON");
  return json;
}

template <typename Message>
Message FromJson(const std::string& json) {
  Message message;
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = true;
  const auto status = google::protobuf::util::JsonStringToMessage(json, &message, options);
  if (!status.ok()) throw std::runtime_error("stored JSON is not a " + message.GetTypeName() + ": " + json);
  return message;
}

}  // namespace vantage::mission
