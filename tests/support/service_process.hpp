#pragma once

// A Vantage service binary run by a test on a free loopback port, killed (SIGKILL, like a crash; the graceful drain
// takes seconds and no test needs it) by Kill() or at the end. It is given a fresh service token in a 0600 file, as
// a deployment gives it one, and the test's clients present that token through channel_settings().

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include "vantage/auth/token.hpp"
#include "vantage/rpc/channel.hpp"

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

// Whether something accepts TCP connections on 127.0.0.1:port (whatever it speaks: plaintext or TLS).
inline bool AcceptsConnections(int port) {
  const int socket_fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  const bool accepted = connect(socket_fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0;
  close(socket_fd);
  return accepted;
}

// A file only this user can read (mkstemp makes it 0600), removed with the object.
class SecretFile {
 public:
  explicit SecretFile(const std::string& content) {
    std::string name = (std::filesystem::temp_directory_path() / "vantage-secret-XXXXXX").string();
    const int fd = mkstemp(name.data());
    if (fd < 0) throw std::runtime_error("mkstemp failed");
    close(fd);
    path_ = name;
    std::ofstream(path_, std::ios::binary | std::ios::trunc) << content << "\n";
  }
  ~SecretFile() { std::filesystem::remove(path_); }
  SecretFile(const SecretFile&) = delete;
  SecretFile& operator=(const SecretFile&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

struct ServiceProcessOptions {
  std::vector<std::string> arguments;    // flags beyond --listen, --log-level and --service-token-file
  bool service_token = true;             // false: started without one (a service then refuses to start)
  std::vector<std::string> environment;  // NAME=value entries added to the test's own environment
};

class ServiceProcess {
 public:
  explicit ServiceProcess(std::string binary, ServiceProcessOptions options = {}, int port = FreePort())
      : binary_(std::move(binary)),
        options_(std::move(options)),
        port_(port),
        service_token_(auth::NewToken()),
        token_file_(service_token_) {
    Start();
  }
  ~ServiceProcess() { Kill(); }
  ServiceProcess(const ServiceProcess&) = delete;
  ServiceProcess& operator=(const ServiceProcess&) = delete;

  // Starts the binary and waits until it accepts connections (a binary that exits at start fails the test).
  void Start() {
    std::vector<std::string> arguments = {binary_, "--listen=127.0.0.1:" + std::to_string(port_), "--log-level=warn"};
    if (options_.service_token) arguments.push_back("--service-token-file=" + token_file_.path().string());
    arguments.insert(arguments.end(), options_.arguments.begin(), options_.arguments.end());
    std::vector<char*> argv;
    for (std::string& argument : arguments) argv.push_back(argument.data());
    argv.push_back(nullptr);
    std::vector<std::string> environment = options_.environment;
    for (char** entry = environ; *entry; ++entry) environment.emplace_back(*entry);
    std::vector<char*> envp;
    for (std::string& entry : environment) envp.push_back(entry.data());
    envp.push_back(nullptr);
    ASSERT_EQ(posix_spawn(&pid_, binary_.c_str(), nullptr, nullptr, argv.data(), envp.data()), 0) << binary_;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!AcceptsConnections(port_)) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        FAIL() << binary_ << " exited at start (status " << status << ")";
      }
      ASSERT_LT(std::chrono::steady_clock::now(), deadline) << binary_ << " did not listen within 20 s";
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  void Kill() {
    if (pid_ <= 0) return;
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }
  int port() const { return port_; }
  const std::string& service_token() const { return service_token_; }
  // How the mission service reaches it: its address, presenting its service token.
  ChannelSettings channel_settings() const {
    ChannelSettings settings;
    settings.address = address();
    settings.bearer_token = service_token_;
    return settings;
  }

 private:
  std::string binary_;
  ServiceProcessOptions options_;
  int port_;
  pid_t pid_ = -1;
  std::string service_token_;
  SecretFile token_file_;
};

}  // namespace vantage::testing
