#include "token_commands.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <iostream>

#include <google/protobuf/util/json_util.h>

#include "ctl_calls.hpp"
#include "vantage/auth/grpc_auth.hpp"

namespace vantage {
namespace {

std::string JsonLine(const google::protobuf::Message& message) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  std::string json;
  (void)google::protobuf::util::MessageToJsonString(message, &json, options);
  return json;
}

// The secret into a file only its owner may read: created 0600, and an existing file made 0600 before a byte of the
// secret is written to it.
bool WriteSecretFile(const std::string& path, const std::string& secret) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) return false;
  const std::string line = secret + "\n";
  bool written = ::fchmod(fd, 0600) == 0;
  for (std::size_t done = 0; written && done < line.size();) {
    const ssize_t wrote = ::write(fd, line.data() + done, line.size() - done);
    written = wrote > 0;
    if (written) done += static_cast<std::size_t>(wrote);
  }
  return ::close(fd) == 0 && written;
}

int Create(v1::Admin::Stub& admin, const std::string& token, const Flags& flags) {
  v1::CreateTokenRequest request;
  request.set_role(flags.Get("role"));
  // --robot-name has a default (create-mission's), so it is sent only for a robot token.
  if (request.role() == "robot") request.set_robot_name(flags.Get("robot-name"));
  request.set_label(flags.Get("label"));
  const double expires_in_s = flags.GetDouble("expires-in-s");
  if (!(expires_in_s >= 0 && expires_in_s <= 1e12) ||
      expires_in_s != static_cast<double>(static_cast<long long>(expires_in_s))) {
    std::cerr << "vantage-ctl: --expires-in-s must be a whole number of seconds (0: never)\n";
    return 2;
  }
  request.set_expires_in_s(static_cast<std::uint64_t>(expires_in_s));
  grpc::ClientContext context;
  auth::AttachToken(context, token);
  context.set_deadline(In(10));
  v1::CreateTokenResponse response;
  const grpc::Status status = admin.CreateToken(&context, request, &response);
  if (!status.ok()) return Fail("CreateToken", status);
  const std::string out = flags.Get("out");
  if (out.empty()) {
    std::cout << response.secret() << "\n";
  } else if (!WriteSecretFile(out, response.secret())) {
    std::cerr << "vantage-ctl: cannot write the token to " << out << " (token " << response.token().token_id()
              << " was made; revoke it)\n";
    return 1;
  }
  std::cerr << JsonLine(response.token()) << "\n";
  return 0;
}

int List(v1::Admin::Stub& admin, const std::string& token) {
  grpc::ClientContext context;
  auth::AttachToken(context, token);
  context.set_deadline(In(10));
  v1::ListTokensResponse response;
  const grpc::Status status = admin.ListTokens(&context, {}, &response);
  if (!status.ok()) return Fail("ListTokens", status);
  for (const v1::Token& listed : response.tokens()) std::cout << JsonLine(listed) << "\n";
  return 0;
}

int Revoke(v1::Admin::Stub& admin, const std::string& token, const Flags& flags) {
  grpc::ClientContext context;
  auth::AttachToken(context, token);
  context.set_deadline(In(10));
  v1::RevokeTokenRequest request;
  request.set_token_id(flags.Get("token-id"));
  v1::Token response;
  const grpc::Status status = admin.RevokeToken(&context, request, &response);
  if (!status.ok()) return Fail("RevokeToken", status);
  std::cout << JsonLine(response) << "\n";
  return 0;
}

}  // namespace

int TokenCommand(v1::Admin::Stub& admin, const std::string& token, const std::string& subcommand, const Flags& flags) {
  if (subcommand == "create") return Create(admin, token, flags);
  if (subcommand == "list") return List(admin, token);
  if (subcommand == "revoke") return Revoke(admin, token, flags);
  std::cerr << "vantage-ctl: token create|list|revoke, not '" << subcommand << "'\n";
  return 2;
}

}  // namespace vantage
