#pragma once

// A Vantage service binary run by a test on a free loopback port, killed (SIGKILL, like a crash; the graceful drain
// takes seconds and no test needs it) by Kill() or at the end.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>

#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

extern char** environ;

namespace vantage::testing {

// A port the kernel just handed out on 127.0.0.1, so concurrent test binaries do not collide.
inline int FreePort() {
  const int socket_fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof(address);
  bind(socket_fd, reinterpret_cast<sockaddr*>(&address), length);
  getsockname(socket_fd, reinterpret_cast<sockaddr*>(&address), &length);
  close(socket_fd);
  return ntohs(address.sin_port);
}

class ServiceProcess {
 public:
  explicit ServiceProcess(std::string binary, int port = FreePort()) : binary_(std::move(binary)), port_(port) {
    Start();
  }
  ~ServiceProcess() { Kill(); }
  ServiceProcess(const ServiceProcess&) = delete;
  ServiceProcess& operator=(const ServiceProcess&) = delete;

  // Starts the binary and waits until it accepts connections.
  void Start() {
    const std::string listen = "--listen=127.0.0.1:" + std::to_string(port_);
    const std::string log_level = "--log-level=warn";
    char* argv[] = {binary_.data(), const_cast<char*>(listen.c_str()), const_cast<char*>(log_level.c_str()), nullptr};
    ASSERT_EQ(posix_spawn(&pid_, binary_.c_str(), nullptr, nullptr, argv, environ), 0) << binary_;
    // A subchannel of its own: one shared with channels to the killed process could still look connected to it.
    grpc::ChannelArguments arguments;
    arguments.SetInt(GRPC_ARG_USE_LOCAL_SUBCHANNEL_POOL, 1);
    auto channel = grpc::CreateCustomChannel(address(), grpc::InsecureChannelCredentials(), arguments);
    ASSERT_TRUE(channel->WaitForConnected(std::chrono::system_clock::now() + std::chrono::seconds(20))) << binary_;
  }
  void Kill() {
    if (pid_ <= 0) return;
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }

 private:
  std::string binary_;
  int port_;
  pid_t pid_ = -1;
};

}  // namespace vantage::testing
