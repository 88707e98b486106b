#pragma once

// What a running server tells about itself over gRPC server reflection (the services and each one's methods), and
// calls by method name with an empty request, as an attacker who knows only the address would make them.

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <google/protobuf/descriptor.pb.h>
#include <grpcpp/generic/generic_stub.h>
#include <grpcpp/grpcpp.h>

#include "reflection/reflection_messages.pb.h"
#include "vantage/auth/grpc_auth.hpp"

namespace vantage::testing {

inline constexpr char kReflectionService[] = "grpc.reflection.v1alpha.ServerReflection";
inline constexpr char kHealthService[] = "grpc.health.v1.Health";

inline grpc::ByteBuffer BufferOf(const std::string& bytes) {
  grpc::Slice slice(bytes);
  return grpc::ByteBuffer(&slice, 1);
}

inline std::string BytesOf(const grpc::ByteBuffer& buffer) {
  std::vector<grpc::Slice> slices;
  std::string bytes;
  if (!buffer.Dump(&slices).ok()) return bytes;
  for (const grpc::Slice& slice : slices) bytes.append(reinterpret_cast<const char*>(slice.begin()), slice.size());
  return bytes;
}

// One ServerReflectionInfo stream: each Ask writes a request and reads its answer.
class ReflectionStream {
 public:
  explicit ReflectionStream(const std::shared_ptr<grpc::Channel>& channel) : stub_(channel) {
    context_.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
    call_ = stub_.PrepareCall(&context_, std::string("/") + kReflectionService + "/ServerReflectionInfo", &queue_);
    call_->StartCall(this);
    open_ = Next();
  }
  ~ReflectionStream() {
    Finish();
    queue_.Shutdown();
    void* tag = nullptr;
    bool ok = false;
    while (queue_.Next(&tag, &ok)) {
    }
  }
  ReflectionStream(const ReflectionStream&) = delete;
  ReflectionStream& operator=(const ReflectionStream&) = delete;

  std::optional<reflection::ServerReflectionResponse> Ask(const reflection::ServerReflectionRequest& request) {
    if (!open_) return std::nullopt;
    call_->Write(BufferOf(request.SerializeAsString()), this);
    grpc::ByteBuffer answer;
    if (!Next()) return Closed();
    call_->Read(&answer, this);
    if (!Next()) return Closed();
    reflection::ServerReflectionResponse response;
    if (!response.ParseFromString(BytesOf(answer))) return Closed();
    return response;
  }

  // The stream's status: OK after a served conversation, UNIMPLEMENTED where reflection is not served.
  grpc::Status Finish() {
    if (!finished_) {
      finished_ = true;
      if (open_) {
        call_->WritesDone(this);
        Next();
      }
      call_->Finish(&status_, this);
      Next();
    }
    return status_;
  }

 private:
  bool Next() {
    void* tag = nullptr;
    bool ok = false;
    return queue_.Next(&tag, &ok) && ok;
  }
  std::nullopt_t Closed() {
    open_ = false;
    return std::nullopt;
  }

  grpc::GenericStub stub_;
  grpc::ClientContext context_;
  grpc::CompletionQueue queue_;
  std::unique_ptr<grpc::GenericClientAsyncReaderWriter> call_;
  bool open_ = false;
  bool finished_ = false;
  grpc::Status status_;
};

struct ReflectedServices {
  grpc::Status status;  // of the reflection stream
  std::vector<std::string> services;
  std::vector<std::string> methods;  // every listed service's methods as call paths, "/package.Service/Method"
};

// Lists the server's services and, from the file descriptors reflection returns, each one's methods.
inline ReflectedServices Reflect(const std::shared_ptr<grpc::Channel>& channel) {
  ReflectedServices reflected;
  ReflectionStream stream(channel);
  reflection::ServerReflectionRequest list;
  list.set_list_services("*");
  const std::optional<reflection::ServerReflectionResponse> listed = stream.Ask(list);
  if (listed) {
    for (const reflection::ServiceResponse& service : listed->list_services_response().service()) {
      reflected.services.push_back(service.name());
    }
  }
  for (const std::string& service : reflected.services) {
    reflection::ServerReflectionRequest request;
    request.set_file_containing_symbol(service);
    const std::optional<reflection::ServerReflectionResponse> answer = stream.Ask(request);
    if (!answer) break;
    // The answer holds the file that defines the service and the files it imports.
    for (const std::string& bytes : answer->file_descriptor_response().file_descriptor_proto()) {
      google::protobuf::FileDescriptorProto file;
      if (!file.ParseFromString(bytes)) continue;
      for (const google::protobuf::ServiceDescriptorProto& defined : file.service()) {
        const std::string name = file.package().empty() ? defined.name() : file.package() + "." + defined.name();
        if (name != service) continue;
        for (const google::protobuf::MethodDescriptorProto& method : defined.method()) {
          reflected.methods.push_back("/" + name + "/" + method.name());
        }
      }
    }
  }
  reflected.status = stream.Finish();
  return reflected;
}

// Calls `path` with an empty request (and `token`, when not empty); the answer's bytes go to `response`.
inline grpc::Status CallByName(const std::shared_ptr<grpc::Channel>& channel, const std::string& path,
                               const std::string& token, std::string* response = nullptr) {
  grpc::GenericStub stub(channel);
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
  auth::AttachToken(context, token);
  grpc::CompletionQueue queue;
  std::unique_ptr<grpc::GenericClientAsyncResponseReader> call =
      stub.PrepareUnaryCall(&context, path, BufferOf(""), &queue);
  call->StartCall();
  grpc::ByteBuffer answer;
  grpc::Status status;
  call->Finish(&answer, &status, &status);
  void* tag = nullptr;
  bool ok = false;
  queue.Next(&tag, &ok);
  queue.Shutdown();
  while (queue.Next(&tag, &ok)) {
  }
  if (response && status.ok()) *response = BytesOf(answer);
  return status;
}

}  // namespace vantage::testing
